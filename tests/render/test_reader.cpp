// run.h5 reader: round trip through a file written with the HDF5 C API per the format doc,
// and the errors for missing and foreign files.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/io/run_reader.h"
#include "render_test_support.h"

namespace chipdem::io {
namespace {

namespace fs = std::filesystem;
using render::testing::outputDir;
using render::testing::testScene;
using render::testing::writeRunFile;

std::string roundTripFile() {
  static const std::string path = [] {
    std::string p = outputDir() + "/reader_roundtrip." + std::to_string(::getpid()) + ".h5";
    static render::testing::RemoveAtExit cleanup{p};
    writeRunFile(p, testScene(), 3);
    return p;
  }();
  return path;
}

TEST(RunReader, ReadsStaticDataAndGeometry) {
  RunReader r(roundTripFile());
  const RunStatic& s = r.staticData();
  const auto& ref = testScene().run;
  EXPECT_EQ(s.format_version, 1);
  EXPECT_EQ(s.program_version, "test");
  EXPECT_EQ(s.scene_source, "<test>");
  EXPECT_EQ(s.scene_preset, "test");
  EXPECT_NE(s.scene_resolved_toml.find("steady_state_start_fraction"), std::string::npos);
  ASSERT_EQ(s.particleCount(), ref.particleCount());
  EXPECT_EQ(s.radius_m, ref.radius_m);
  EXPECT_EQ(s.kind, ref.kind);
  EXPECT_EQ(s.clamped, ref.clamped);
  EXPECT_EQ(s.initial_position_m, ref.initial_position_m);
  EXPECT_EQ(s.tool_outline_m, ref.tool_outline_m);
  EXPECT_DOUBLE_EQ(s.geometry.depth_of_cut_m, ref.geometry.depth_of_cut_m);
  EXPECT_DOUBLE_EQ(s.geometry.machined_surface_y_m, ref.geometry.machined_surface_y_m);
  EXPECT_DOUBLE_EQ(s.geometry.cutting_speed_m_per_s, ref.geometry.cutting_speed_m_per_s);
  EXPECT_EQ(r.frameCount(), 3);
}

TEST(RunReader, ReadsFrames) {
  RunReader r(roundTripFile());
  const auto& ref = testScene().frame;
  FrameState f = r.readFrame(2);
  EXPECT_EQ(f.index, 2);
  EXPECT_DOUBLE_EQ(f.time_s, ref.time_s + 2 * 2.5e-6);
  EXPECT_EQ(f.step, ref.step + 2 * 2500);
  EXPECT_DOUBLE_EQ(f.F_c_N_per_mm, ref.F_c_N_per_mm + 2);
  EXPECT_DOUBLE_EQ(f.tool_position_m[0], ref.tool_position_m[0] + 10e-6);
  EXPECT_EQ(f.position_m, ref.position_m);
  EXPECT_EQ(f.velocity_m_per_s, ref.velocity_m_per_s);
  EXPECT_EQ(f.damage, ref.damage);
  EXPECT_EQ(f.stress_MPa, ref.stress_MPa);
  EXPECT_THROW(r.readFrame(3), RunFileError);
  EXPECT_THROW(r.readFrame(-1), RunFileError);
}

TEST(RunReader, ReadsSeriesBondsAndSummary) {
  RunReader r(roundTripFile());
  ForceSeries f = r.readForces();
  EXPECT_EQ(f.size(), 50u);
  EXPECT_DOUBLE_EQ(f.cut_length_mm[10], 0.02);
  ToolContour c = r.readToolContour();
  EXPECT_EQ(c.size(), 21u);
  EXPECT_NEAR(c.normal_pressure_MPa[8], 800, 1e-9);
  ToolPath p = r.readToolPath();
  EXPECT_EQ(p.time_s.size(), 50u);
  auto b = r.readBonds();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->i, testScene().bonds.i);
  ASSERT_EQ(b->broken_time_s.size(), testScene().bonds.broken_time_s.size());
  for (std::size_t k = 0; k < b->broken_time_s.size(); ++k) {
    const double want = testScene().bonds.broken_time_s[k];
    if (std::isnan(want)) EXPECT_TRUE(std::isnan(b->broken_time_s[k])) << k;  // intact
    else EXPECT_EQ(b->broken_time_s[k], want) << k;
  }
  auto s = r.readSummary();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, "completed");
  EXPECT_DOUBLE_EQ(s->mean_F_c_N_per_mm, 40.1);
  EXPECT_EQ(s->bonds_broken, 123);
  EXPECT_FALSE(r.readEnergy());
}

TEST(RunReader, MissingFileNamesThePath) {
  const std::string p = outputDir() + "/does_not_exist.h5";
  try {
    RunReader r(p);
    FAIL() << "no error";
  } catch (const RunFileError& e) {
    EXPECT_EQ(e.path(), p);
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(RunReader, NonHdf5FileIsRejected) {
  const std::string p = outputDir() + "/not_hdf5.h5";
  std::ofstream(p) << "hello\n";
  try {
    RunReader r(p);
    FAIL() << "no error";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
}

TEST(RunReader, ForeignHdf5FileIsRejected) {
  const std::string p = outputDir() + "/foreign.h5";
  hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, 9);
  hid_t a = H5Acreate2(f, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, "other-fmt");  // fixed-length string attribute, wrong value
  H5Aclose(a);
  H5Tclose(type);
  H5Sclose(space);
  H5Fclose(f);
  try {
    RunReader r(p);
    FAIL() << "no error";
  } catch (const RunFileError& e) {
    EXPECT_EQ(e.object(), "/@format");
    EXPECT_NE(std::string(e.what()).find("other-fmt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
  }
  // And one without the attribute at all.
  f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  EXPECT_THROW(RunReader{p}, RunFileError);
}

TEST(RunReader, MissingDatasetIsNamed) {
  const std::string p = outputDir() + "/missing_dataset.h5";
  writeRunFile(p, testScene(), 1);
  hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "/particles/kind", H5P_DEFAULT);
  H5Fclose(f);
  try {
    RunReader r(p);
    FAIL() << "no error";
  } catch (const RunFileError& e) {
    EXPECT_EQ(e.object(), "/particles/kind");
    EXPECT_NE(std::string(e.what()).find("/particles/kind"), std::string::npos);
  }
}

}  // namespace
}  // namespace chipdem::io
