// A run.h5 written by a real (short) cut, then damaged on disk: bytes flipped inside a dataset's
// data or an object's header, a frame group deleted. The reader names the dataset or group and
// says it is damaged; it never reads other numbers or calls a damaged object "missing".
#include <gtest/gtest.h>
#include <unistd.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "engine/io/run_reader.h"
#include "engine/io/run_writer.h"
#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

// One short preview cut, run once per test process (ctest runs each test in its own, two at a
// time: a folder per process keeps them apart) and removed at its exit; each test works on its
// own copy.
struct RemovedAtExit {
  fs::path dir;
  ~RemovedAtExit() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const std::string& cleanRun() {
  static RemovedAtExit folder{fs::path(CHIPDEM_BINARY_DIR) / "test_output" /
                              ("run_file_damage." + std::to_string(::getpid()))};
  static const std::string path = [] {
    SceneSources src;
    src.preset = "preview";
    src.overrides = {"cut.cut_length_mm=0.01"};
    const SceneSpec scene = loadScene(src);
    const fs::path dir = folder.dir;
    fs::remove_all(dir);
    fs::create_directories(dir);
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.resolved_scene_toml = printScene(scene);
    const RunOutcome out = runCut(scene, opt);
    EXPECT_EQ(out.summary.status, RunStatus::Completed) << out.summary.message;
    return out.h5_path;
  }();
  return path;
}

std::string copyOf(const std::string& name) {
  const fs::path to = fs::path(cleanRun()).parent_path() / (name + ".h5");
  fs::copy_file(cleanRun(), to, fs::copy_options::overwrite_existing);
  return to.string();
}

// File offset of the first chunk of a chunked dataset (or the start of a contiguous one).
haddr_t dataOffset(const std::string& path, const std::string& dataset) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0;
  const hid_t space = H5Dget_space(d);
  EXPECT_GE(H5Dget_chunk_info(d, space, 0, nullptr, nullptr, &addr, &size), 0) << dataset << " is not chunked";
  EXPECT_GT(size, 64u);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return addr;
}

// File offset of an object's header.
haddr_t headerOffset(const std::string& path, const std::string& object) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5O_info_t info;
  EXPECT_GE(H5Oget_info_by_name(f, object.c_str(), &info, H5P_DEFAULT), 0);
  H5Fclose(f);
  return info.addr;
}

void flipBytes(const std::string& path, haddr_t at, int count) {
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  ASSERT_TRUE(io);
  for (int k = 0; k < count; ++k) {
    io.seekg(static_cast<std::streamoff>(at + k));
    const char c = static_cast<char>(io.get() ^ 0x5a);
    io.seekp(static_cast<std::streamoff>(at + k));
    io.put(c);
  }
}

std::string errorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const io::RunFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RunFileError";
  return "";
}

TEST(DamagedRun, RunFileCarriesChecksumsAndItsFormatVersion) {
  io::RunReader r(cleanRun());
  EXPECT_EQ(r.staticData().format_version, kRunFormatVersion);
  ASSERT_GE(r.frameCount(), 2);
  const hid_t f = H5Fopen(cleanRun().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (const char* name : {"/particles/radius_m", "/frames/000001/position_m", "/forces/F_c_N_per_mm",
                           "/bonds/i", "/failures/time_s"}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << name;
    const hid_t dcpl = H5Dget_create_plist(d);
    unsigned flags = 0;
    std::size_t n = 0;
    char filter[16];
    const hid_t space = H5Dget_space(d);
    if (H5Sget_simple_extent_npoints(space) > 0) {
      EXPECT_GE(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, sizeof filter, filter, nullptr), 0)
          << name << " has no Fletcher32 checksum";
    }
    H5Sclose(space);
    H5Pclose(dcpl);
    H5Dclose(d);
  }
  H5Fclose(f);
}

TEST(DamagedRun, FlippedBytesInAFrameDatasetAreReportedAsDamaged) {
  const std::string path = copyOf("flipped_frame");
  flipBytes(path, dataOffset(path, "/frames/000001/position_m") + 24, 16);
  io::RunReader r(path);
  EXPECT_NO_THROW(r.readFrame(0));
  const std::string what = errorOf([&] { r.readFrame(1); });
  EXPECT_NE(what.find("/frames/000001/position_m"), std::string::npos) << what;
  EXPECT_NE(what.find("damaged"), std::string::npos) << what;
  EXPECT_NE(what.find("checksum"), std::string::npos) << what;
}

TEST(DamagedRun, FlippedBytesInTheForcesAreReportedAsDamaged) {
  const std::string path = copyOf("flipped_forces");
  flipBytes(path, dataOffset(path, "/forces/F_c_N_per_mm") + 8, 200);
  io::RunReader r(path);
  const std::string what = errorOf([&] { r.readForces(); });
  EXPECT_NE(what.find("/forces/F_c_N_per_mm"), std::string::npos) << what;
  EXPECT_NE(what.find("damaged"), std::string::npos) << what;
}

// Metadata carries checksums too: a damaged group header is "damaged", not "attribute missing".
TEST(DamagedRun, FlippedBytesInAGroupHeaderAreReportedAsDamaged) {
  const std::string path = copyOf("flipped_summary_header");
  flipBytes(path, headerOffset(path, "/summary") + 12, 4);
  io::RunReader r(path);
  const std::string what = errorOf([&] { r.readSummary(); });
  EXPECT_NE(what.find("/summary"), std::string::npos) << what;
  EXPECT_NE(what.find("damaged"), std::string::npos) << what;
  EXPECT_EQ(what.find("attribute missing"), std::string::npos) << what;
}

TEST(DamagedRun, AFrameGroupDeletedFromARealRunIsNamed) {
  for (const bool last : {false, true}) {
    const std::string path = copyOf(last ? "deleted_last_frame" : "deleted_frame");
    int frames = 0;
    {
      io::RunReader r(path);
      frames = r.frameCount();
    }
    ASSERT_GE(frames, 3);
    const std::string group = io::RunReader::frameGroupName(last ? frames - 1 : 1);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(f, group.c_str(), H5P_DEFAULT), 0);
    H5Fclose(f);
    const std::string what = errorOf([&] { io::RunReader r(path); });
    EXPECT_NE(what.find(group), std::string::npos) << what;
    EXPECT_NE(what.find("missing"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace chipdem
