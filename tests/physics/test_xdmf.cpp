// run.xdmf is how ParaView and VisIt open run.h5: every dataset it names must exist there, with
// one temporal grid per frame, in the frames' order and at their times.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Whether run.h5 holds a dataset (or group) at every step of this path.
bool pathExists(hid_t file, const std::string& path) {
  std::string so_far;
  std::stringstream parts(path);
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty()) continue;
    so_far += "/" + part;
    if (H5Lexists(file, so_far.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

TEST(Xdmf, EveryDatasetItNamesIsInRunH5OneGridPerFrame) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=0.03"};
  const SceneSpec scene = loadScene(src);
  const fs::path dir = fs::path(CHIPDEM_BINARY_DIR) / "test_output" / "xdmf";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.resolved_scene_toml = printScene(scene);
  const RunOutcome run = runCut(scene, opt);
  ASSERT_EQ(run.summary.status, RunStatus::Completed) << run.summary.message;

  const std::string xdmf = readText(run.xdmf_path);
  const hid_t file = H5Fopen(run.h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hsize_t frames = 0;
  const hid_t group = H5Gopen2(file, "/frames", H5P_DEFAULT);
  ASSERT_GE(group, 0);
  H5Gget_num_objs(group, &frames);
  H5Gclose(group);
  ASSERT_GE(frames, 2u);

  const std::regex grid("<Grid Name=\"frame_([0-9]+)\" GridType=\"Uniform\">\\s*<Time Value=\"([^\"]+)\"/>");
  std::vector<double> times;
  long expected = 0;
  for (auto m = std::sregex_iterator(xdmf.begin(), xdmf.end(), grid); m != std::sregex_iterator(); ++m, ++expected) {
    EXPECT_EQ(std::stol((*m)[1].str()), expected) << "grids in frame order";
    times.push_back(std::stod((*m)[2].str()));
  }
  EXPECT_EQ(static_cast<hsize_t>(times.size()), frames) << "one grid per frame in run.h5";
  for (std::size_t k = 1; k < times.size(); ++k) EXPECT_GT(times[k], times[k - 1]) << "frame " << k;

  const std::string h5_name = fs::path(run.h5_path).filename().string();
  const std::regex item("Format=\"HDF\">([^<:]+):([^<]+)</DataItem>");
  long items = 0;
  for (auto m = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); m != std::sregex_iterator(); ++m, ++items) {
    EXPECT_EQ((*m)[1].str(), h5_name);
    EXPECT_TRUE(pathExists(file, (*m)[2].str())) << (*m)[2].str() << " named in run.xdmf is not in run.h5";
  }
  EXPECT_GE(items, static_cast<long>(2 * frames)) << "a position and more for each frame";
  H5Fclose(file);
}

}  // namespace
}  // namespace chipdem
