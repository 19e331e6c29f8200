// The measures of a case's run from synthetic series with hand-counted answers: contact share,
// load-drop segments, sub-surface damage depth, energy shares.
#include <gtest/gtest.h>

#include <cmath>

#include "studies/force_trace_measures.h"
#include "studies/validation_metrics.h"

namespace chipdem::studies {
namespace {

std::vector<double> cutOf(std::size_t n, double step_mm) {
  std::vector<double> cut;
  for (std::size_t k = 0; k < n; ++k) cut.push_back(step_mm * static_cast<double>(k));
  return cut;
}

TEST(ContactShare, CountsTheSamplesAboveTheShareOfTheWindowMean) {
  // Window [0.2, 0.9]: samples 2..9 (8 of them), mean 10; above 1 N/mm: 6 of 8.
  const std::vector<double> cut = cutOf(12, 0.1);
  const std::vector<double> F_c = {100, 100, 20, 0.5, 20, 1, 10, 10, 10, 9, 100, 100};
  EXPECT_DOUBLE_EQ(contactShare(cut, F_c, SteadyWindow{0.2, 0.9}, 0.10), 6.0 / 8.0);
  EXPECT_DOUBLE_EQ(contactShare(cut, F_c, SteadyWindow{0.2, 0.9}, 0.0), 1.0);
  EXPECT_TRUE(std::isnan(contactShare(cut, F_c, SteadyWindow{5, 6}, 0.1)));
}

TEST(LoadDrops, CountsCyclesLargerThanTheShareOfTheMean) {
  // Saw teeth: rise to 20, fall to 0, every 5 samples (0.5 mm); noise of +-1 on the ramps.
  const std::vector<double> cut = cutOf(20, 0.1);
  const std::vector<double> F_c = {0, 5, 11, 10, 20, 0, 6, 12, 11, 20, 0, 5, 10, 9, 20, 0, 5, 10, 15, 20};
  const LoadDrops drops = loadDrops(cut, F_c, SteadyWindow{0, 2}, 0.5);  // mean 9.45: drops > 4.725
  EXPECT_EQ(drops.count, 3);
  ASSERT_EQ(drops.peak_at_mm.size(), 3u);
  EXPECT_DOUBLE_EQ(drops.peak_at_mm[0], 0.4);
  EXPECT_DOUBLE_EQ(drops.peak_at_mm[2], cut[14]);
  EXPECT_DOUBLE_EQ(drops.meanSpacingMm(), (cut[14] - 0.4) / 2);
  // Each drop is 20: a share up to 20 / 9.45 counts them all, a larger one none.
  EXPECT_EQ(loadDrops(cut, F_c, SteadyWindow{0, 2}, 2.1).count, 3);
  EXPECT_EQ(loadDrops(cut, F_c, SteadyWindow{0, 2}, 2.2).count, 0);
  EXPECT_TRUE(std::isnan(loadDrops(cut, F_c, SteadyWindow{0, 2}, 2.2).meanSpacingMm()));
}

TEST(LoadDrops, NoiseBelowTheHysteresisCountsNothing) {
  const std::vector<double> cut = cutOf(8, 0.1);
  const std::vector<double> F_c = {10, 12, 9, 11, 8, 12, 10, 11};  // swings of 4 against a threshold of 5.4
  EXPECT_EQ(loadDrops(cut, F_c, SteadyWindow{0, 1}, 0.5).count, 0);
  const std::vector<double> zero(8, 0.0);
  EXPECT_EQ(loadDrops(cut, zero, SteadyWindow{0, 1}, 0.5).count, 0);
}

io::FailureCensus censusOf(const std::vector<double>& tool_dy_um, const std::vector<std::uint8_t>& mode) {
  io::FailureCensus census;
  census.tool_dy_um = tool_dy_um;
  census.mode = mode;
  census.bond.assign(mode.size(), 0);
  return census;
}

TEST(DamageDepth, QuantileOfTheBondsBrokenBelowTheCutPlane) {
  // Below the plane: 1..100 um (100 bonds); above it and outflow cuts do not count.
  std::vector<double> dy;
  std::vector<std::uint8_t> mode;
  for (int k = 1; k <= 100; ++k) dy.push_back(-k), mode.push_back(1);
  dy.insert(dy.end(), {5, 10, -500}), mode.insert(mode.end(), {2, 3, 4});
  EXPECT_DOUBLE_EQ(damageDepthBelowCutMm(censusOf(dy, mode), 0.99), 0.099);
  EXPECT_DOUBLE_EQ(damageDepthBelowCutMm(censusOf(dy, mode), 1.0), 0.100);
  EXPECT_DOUBLE_EQ(damageDepthBelowCutMm(censusOf(dy, mode), 0.0), 0.001);
  EXPECT_EQ(damageDepthBelowCutMm(censusOf({3, 0}, {1, 1}), 0.99), 0);
}

TEST(EnergyShares, OfTheToolsWorkAtTheLastSample) {
  io::EnergySeries e;
  e.time_s = {0, 1};
  e.tool_work_J_per_mm = {0, 10};
  e.fracture_dissipated_J_per_mm = {0, 2};
  e.friction_dissipated_J_per_mm = {0, 4};
  e.damping_dissipated_J_per_mm = {0, 3};
  e.outflow_J_per_mm = {0, 0.5};
  e.kinetic_J_per_mm = {0, 0.1}, e.bond_J_per_mm = {0, 0.2}, e.contact_J_per_mm = {0, 0.2};
  const EnergyShares s = energySharesAtEnd(e);
  EXPECT_DOUBLE_EQ(s.fracture, 0.2);
  EXPECT_DOUBLE_EQ(s.friction, 0.4);
  EXPECT_DOUBLE_EQ(s.damping, 0.3);
  EXPECT_DOUBLE_EQ(s.outflow, 0.05);
  EXPECT_DOUBLE_EQ(s.stored, 0.05);
  e.tool_work_J_per_mm = {0, 0};
  EXPECT_TRUE(std::isnan(energySharesAtEnd(e).fracture));
}

}  // namespace
}  // namespace chipdem::studies
