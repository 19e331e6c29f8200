// Short preview cuts at the four canonical fibre orientations: each runs to completion, forms
// a chip, pushes back on the tool, keeps its energy balance, and repeats bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>

#include "engine/io/run_reader.h"
#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

SceneSpec shortCut(double theta_deg) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=0.1", "specimen.fibre_orientation_deg=" + std::to_string(theta_deg)};
  return loadScene(src);
}

RunOutcome runInto(const SceneSpec& scene, const std::string& name) {
  const fs::path dir = fs::path(CHIPDEM_BINARY_DIR) / "test_output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  return runCut(scene, opt);
}

class FullCut : public ::testing::TestWithParam<double> {};

TEST_P(FullCut, RunsFormsAChipAndResistsTheTool) {
  const double theta = GetParam();
  const SceneSpec scene = shortCut(theta);
  const RunOutcome out = runInto(scene, "full_cut_" + std::to_string(int(theta)));
  const RunSummary& s = out.summary;
  ASSERT_EQ(s.status, RunStatus::Completed) << s.message;
  EXPECT_GT(s.chip_particles, 0) << "no disc left the original free surface";
  EXPECT_GT(s.bonds_broken, 0);
  EXPECT_LT(s.energy_balance_error, scene.numerics.max_energy_balance_error);
  // The file the run wrote reads back with the same summary and one frame per interval.
  io::RunReader reader(out.h5_path);
  const auto F_c = reader.readForces().F_c_N_per_mm;
  EXPECT_GT(std::accumulate(F_c.begin(), F_c.end(), 0.0), 0.0) << "the tool met no resistance";
  // At 135 deg the brittle default material splits along the fibres ahead of the tool and the
  // block is thrown clear within the first 0.05 mm (docs/accuracy.md, "Stable region"): no
  // steady state to push on. (It passed before only on energy the crack faces created.) At 0 deg
  // the same with the hashin-matrix preset: the layer above the cut parts along the interface
  // and is pushed clear by 0.05 mm of cut (F_c 0 from the 50th of 111 samples on).
  if (theta != 135.0 && theta != 0.0) EXPECT_GT(s.mean_F_c_N_per_mm, 0.0);
  EXPECT_EQ(reader.frameCount(), s.frames);
  const auto summary = reader.readSummary();
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->mean_F_c_N_per_mm, s.mean_F_c_N_per_mm);
  // The failure census: one row per failure and outflow cut, the failures as the summary counts
  // them, each at a finite place from the tool with its damage in [0, 1); the fracture account's
  // parts add up to its total.
  const auto census = reader.readFailures();
  ASSERT_TRUE(census.has_value());
  long failures = 0, crushed = 0;
  for (std::size_t e = 0; e < census->size(); ++e) {
    if (census->mode[e] == 4) continue;
    ++failures;
    crushed += census->mode[e] == 3;
    EXPECT_TRUE(std::isfinite(census->tool_distance_um[e])) << e;
    EXPECT_GE(census->damage[e], 0) << e;
    EXPECT_LT(census->damage[e], 1) << e;
  }
  EXPECT_EQ(failures, s.bonds_broken);
  EXPECT_EQ(crushed, s.bonds_broken_compressive);
  EXPECT_GE(s.bonds_broken_near_tool_share, 0);
  EXPECT_LE(s.bonds_broken_near_tool_share, 1);
  const double parts = s.fracture_mode_I_J_per_mm + s.fracture_mode_II_J_per_mm + s.fracture_crushing_J_per_mm +
                       s.fracture_released_J_per_mm;
  const auto energy = reader.readEnergy();
  ASSERT_TRUE(energy.has_value());
  EXPECT_NEAR(parts, energy->fracture_dissipated_J_per_mm.back(), 1e-9 * std::abs(parts) + 1e-15);
}
INSTANTIATE_TEST_SUITE_P(Orientations, FullCut, ::testing::Values(0.0, 45.0, 90.0, 135.0));

TEST(FullCut, RepeatedRunIsBitIdentical) {
  const SceneSpec scene = shortCut(45.0);
  const RunOutcome a = runInto(scene, "repeat_a");
  const RunOutcome b = runInto(scene, "repeat_b");
  io::RunReader ra(a.h5_path), rb(b.h5_path);
  ASSERT_EQ(ra.frameCount(), rb.frameCount());
  const auto last = ra.frameCount() - 1;
  EXPECT_EQ(ra.readFrame(last).position_m, rb.readFrame(last).position_m);
  EXPECT_EQ(ra.readForces().F_c_N_per_mm, rb.readForces().F_c_N_per_mm);
  EXPECT_EQ(ra.readForces().F_t_N_per_mm, rb.readForces().F_t_N_per_mm);
}

TEST(FullCut, OneAndTwoThreadsGiveBitIdenticalResults) {
  // Every sum is per element or per particle in a fixed order (ARCHITECTURE.md), so the thread
  // count changes the speed only. This short preview cut (about 200 discs) runs below
  // kParallelMinParticles, so it checks numerics.threads end to end; the teams themselves are
  // checked in test_granular_threads.cpp (with a tool) and test_sleep.cpp (bonded).
  SceneSpec one = shortCut(90.0), two = shortCut(90.0);
  one.numerics.threads = 1;
  two.numerics.threads = 2;
  const RunOutcome a = runInto(one, "threads_1");
  const RunOutcome b = runInto(two, "threads_2");
  io::RunReader ra(a.h5_path), rb(b.h5_path);
  ASSERT_EQ(ra.frameCount(), rb.frameCount());
  EXPECT_EQ(ra.readFrame(ra.frameCount() - 1).position_m, rb.readFrame(rb.frameCount() - 1).position_m);
  EXPECT_EQ(ra.readForces().F_c_N_per_mm, rb.readForces().F_c_N_per_mm);
  EXPECT_EQ(ra.readForces().F_t_N_per_mm, rb.readForces().F_t_N_per_mm);
  // The tool's work and dissipation, summed from each thread's candidates.
  EXPECT_EQ(a.summary.energy_balance_error, b.summary.energy_balance_error);
}

}  // namespace
}  // namespace chipdem
