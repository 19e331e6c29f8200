// run.h5 with a part missing or damaged: the reader names what is wrong instead of reading
// less (a frame group deleted, /forces deleted, a NaN position).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <vtkImageData.h>
#include <vtkPNGReader.h>

#include <filesystem>
#include <fstream>

#include "engine/io/run_reader.h"
#include "render/render_run.h"
#include "render/run_plots.h"
#include "render_test_support.h"

namespace chipdem::io {
namespace {

using render::testing::outputDir;
using render::testing::testScene;
using render::testing::writeRunFile;
namespace fs = std::filesystem;

// A synthetic run of 4 frames, changed by `damage` through the HDF5 C API.
std::string damagedRun(const std::string& name, const std::function<void(hid_t)>& damage) {
  const std::string path = outputDir() + "/" + name + "." + std::to_string(::getpid()) + ".h5";
  writeRunFile(path, testScene(), 4);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  EXPECT_GE(file, 0);
  damage(file);
  H5Fclose(file);
  return path;
}

// The RunFileError `body` throws; fails the test when it throws none.
std::string errorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const RunFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RunFileError";
  return "";
}

TEST(DamagedRun, AFrameGroupDeletedIsNamedNotSkipped) {
  const std::string path = damagedRun("frame_deleted", [](hid_t f) { H5Ldelete(f, "/frames/000001", H5P_DEFAULT); });
  const std::string what = errorOf([&] { RunReader r(path); });
  EXPECT_NE(what.find("/frames/000001"), std::string::npos) << what;
  EXPECT_NE(what.find("missing"), std::string::npos) << what;
}

TEST(DamagedRun, ForcesDeletedIsNamed) {
  const std::string path = damagedRun("forces_deleted", [](hid_t f) { H5Ldelete(f, "/forces", H5P_DEFAULT); });
  RunReader r(path);
  const std::string what = errorOf([&] { r.readForces(); });
  EXPECT_NE(what.find("/forces"), std::string::npos) << what;
  EXPECT_NE(what.find("missing"), std::string::npos) << what;
}

TEST(DamagedRun, NanPositionNamesFrameAndDisc) {
  const std::string path = damagedRun("nan_position", [](hid_t f) {
    const hid_t d = H5Dopen2(f, "/frames/000002/position_m", H5P_DEFAULT);
    std::vector<double> xy(2 * testScene().run.particleCount());
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xy.data());
    xy[2 * 3 + 1] = std::nan("");  // disc 3, y
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xy.data());
    H5Dclose(d);
  });
  RunReader r(path);
  EXPECT_NO_THROW(r.readFrame(1));
  const std::string what = errorOf([&] { r.readFrame(2); });
  EXPECT_NE(what.find("disc 3 of frame 2"), std::string::npos) << what;
}

// HDF5 reads every element of a string dataset into the buffer, which holds one: an array of
// strings where one belongs must be refused before the read (it wrote past the buffer).
TEST(DamagedRun, AnArrayOfStringsWhereOneBelongsIsRefused) {
  const std::string path = damagedRun("scene_strings", [](hid_t f) {
    H5Ldelete(f, "/scene/resolved_toml", H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    const hsize_t n = 4096;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "/scene/resolved_toml", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::vector<char> text(8 * n, 'x');
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(d);
    H5Sclose(space);
    H5Tclose(type);
  });
  const std::string what = errorOf([&] { RunReader r(path); });
  EXPECT_NE(what.find("/scene/resolved_toml: not a single string"), std::string::npos) << what;
}

vtkSmartPointer<vtkImageData> readPng(const std::string& file) {
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutput();
}

// Pixels of rows [y_from, y_to) (VTK's rows: 0 at the bottom) that differ between two images of one size.
int differingPixels(vtkImageData* a, vtkImageData* b, int y_from, int y_to) {
  const int* dims = a->GetDimensions();
  EXPECT_EQ(dims[0], b->GetDimensions()[0]);
  EXPECT_EQ(dims[1], b->GetDimensions()[1]);
  const int channels = a->GetNumberOfScalarComponents();
  int n = 0;
  for (int y = y_from; y < y_to; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* q = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      for (int c = 0; c < std::min(channels, 3); ++c)
        if (p[c] != q[c]) {
          ++n;
          break;
        }
    }
  return n;
}

// Frame 0 of `run` rendered small into `dir`.
vtkSmartPointer<vtkImageData> firstFrame(const std::string& run, const std::string& dir) {
  render::RenderRunOptions o;
  o.out_dir = outputDir() + "/" + dir + "." + std::to_string(::getpid());
  fs::remove_all(o.out_dir);
  o.frames = "0";
  o.render.width_px = 320;
  o.render.height_px = 180;
  const auto r = render::renderRunFrames(run, o);
  EXPECT_EQ(r.frame_files.size(), 1u);
  return readPng(r.frame_files.at(0));
}

// A run killed before its end (no /summary) or interrupted: its frames and plots say so.
TEST(DamagedRun, IncompleteRunIsLabelledOnItsFramesAndPlots) {
  const std::string complete = damagedRun("complete", [](hid_t) {});
  const std::string killed = damagedRun("killed", [](hid_t f) { H5Ldelete(f, "/summary", H5P_DEFAULT); });
  const std::string interrupted = damagedRun("interrupted", [](hid_t f) {
    const hid_t g = H5Gopen2(f, "/summary", H5P_DEFAULT);
    H5Adelete(g, "status");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 12);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(g, "status", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, "interrupted");
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Gclose(g);
  });
  const double last_us = RunReader(complete).readForces().time_s.back() * 1e6;
  char t[32];
  std::snprintf(t, sizeof t, "%.2f us", last_us);
  EXPECT_EQ(render::incompleteRunLabel(RunReader(complete)), "");
  EXPECT_EQ(render::incompleteRunLabel(RunReader(killed)), std::string("incomplete run: killed at t = ") + t);
  EXPECT_EQ(render::incompleteRunLabel(RunReader(interrupted)).rfind("incomplete run: interrupted at t = ", 0), 0u)
      << render::incompleteRunLabel(RunReader(interrupted));

  // The same frame data, drawn with the label and without: the images differ, in the top
  // half only (where the label is).
  const auto plain = firstFrame(complete, "label_plain");
  const auto labelled = firstFrame(killed, "label_killed");
  EXPECT_GT(differingPixels(plain, labelled, 90, 180), 200) << "no label drawn on the killed run's frame";
  EXPECT_EQ(differingPixels(plain, labelled, 0, 90), 0);

  // Plots: the label ends each title and heads forces.csv.
  const std::string plots = outputDir() + "/label_plots." + std::to_string(::getpid());
  fs::remove_all(plots);
  fs::create_directories(plots);
  render::writeRunPlots(RunReader(killed), plots);
  std::ifstream csv(plots + "/forces.csv");
  std::string first;
  std::getline(csv, first);
  EXPECT_EQ(first, std::string("# incomplete run: killed at t = ") + t);
  const auto withLabel = readPng(plots + "/forces.png");
  const std::string plain_plots = plots + ".plain";
  fs::remove_all(plain_plots);
  fs::create_directories(plain_plots);
  render::forcePlot(RunReader(killed).readForces(), nullptr, 0, 0).writePng(plain_plots + "/forces.png");
  const auto without = readPng(plain_plots + "/forces.png");
  const int h = withLabel->GetDimensions()[1];
  EXPECT_GT(differingPixels(withLabel, without, h * 9 / 10, h), 100) << "the plot's title has no label";
}

}  // namespace
}  // namespace chipdem::io
