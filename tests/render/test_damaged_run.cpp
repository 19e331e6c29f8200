// run.h5 with a part missing or damaged: the reader names what is wrong instead of reading
// less (a frame group deleted, /forces deleted, a NaN position).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "engine/io/run_reader.h"
#include "render_test_support.h"

namespace chipdem::io {
namespace {

using render::testing::outputDir;
using render::testing::testScene;
using render::testing::writeRunFile;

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

}  // namespace
}  // namespace chipdem::io
