// The block's failure screen must give the scalar rules' numbers: each bond's failure index bit
// for bit (failureIndex or hashinFailureIndex, by its type's rule), and "quiet" exactly where
// the bond loop's scalar test (undamaged, in the shortcuts' ranges, both indices below 1) holds.
// The type constants are the table's entries for each bond's type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/laws/beam_block.h"
#include "engine/laws/hashin_failure.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameValue(double a, double b) { return sameBits(a, b) || (std::isnan(a) && std::isnan(b)); }

// Type 0 fails on the bond's stress (no compressive strength: reciprocal 0), types 1 and 2 on
// the discs' traction, with different strengths.
struct ThreeTypes {
  StrengthReciprocals r[3];
  bool hashin[3] = {false, true, true};
  BlockTypeTable table{};
  ThreeTypes() {
    BeamSection s[3] = {fibreSection(), fibreSection(), fibreSection()};
    s[0].compressive_strength = 0;
    s[1].transverse_strength = 50e6, s[1].in_plane_shear_strength = 90e6;
    s[2].transverse_strength = 30e6, s[2].in_plane_shear_strength = 40e6, s[2].compressive_strength = 1e9;
    for (int t = 0; t < 3; ++t) {
      r[t] = StrengthReciprocals(s[t]);
      const BeamSectionConstants c(s[t]);
      table.axial_rigidity[t] = c.axial_rigidity;
      table.bending_rigidity[t] = c.bending_rigidity * (t + 1);
      table.damping_time[t] = 1e-9 * (t + 1);
      table.inv_area[t] = c.inv_area * (t + 2);
      table.bending_stress_factor[t] = c.bending_stress_factor * (t + 3);
      table.shear_stress_factor[t] = c.shear_stress_factor * (t + 4);
      table.normal[t] = hashin[t] ? r[t].transverse : r[t].tensile;
      table.shear[t] = hashin[t] ? r[t].in_plane_shear : r[t].shear;
      table.compressive[t] = r[t].compressive;
      table.hashin[t] = hashin[t] ? 1.0 : 0.0;
    }
  }
};

TEST(BeamBlockScreen, TypeConstantsAreTheTablesEntries) {
  const ThreeTypes types;
  const BlockTypeTable& t = types.table;
  std::mt19937_64 rng(11);
  for (int round = 0; round < 200; ++round) {
    const int n = 1 + round % BeamBlock::kSize;
    BeamBlock b;
    for (int m = 0; m < n; ++m) b.type[m] = static_cast<double>(rng() % 3);
    selectTypeConstants(b, n, t);
    for (int m = 0; m < n; ++m) {
      const int k = static_cast<int>(b.type[m]);
      ASSERT_TRUE(sameBits(b.axial_rigidity[m], t.axial_rigidity[k]) &&
                  sameBits(b.bending_rigidity[m], t.bending_rigidity[k]) &&
                  sameBits(b.damping_time[m], t.damping_time[k]) && sameBits(b.inv_area[m], t.inv_area[k]) &&
                  sameBits(b.bending_stress_factor[m], t.bending_stress_factor[k]) &&
                  sameBits(b.shear_stress_factor[m], t.shear_stress_factor[k]))
          << "bond " << m << " of type " << k;
      ASSERT_TRUE(sameBits(b.normal_r[m], t.normal[k]) && sameBits(b.shear_r[m], t.shear[k]) &&
                  sameBits(b.compressive_r[m], t.compressive[k]) && sameBits(b.on_discs[m], t.hashin[k]))
          << "bond " << m << " of type " << k;
    }
  }
}

// Random stresses around each strength (so that both sides of 1 occur for every index),
// negative zeros, NaNs, bonds past their strength before (peak > 1) and flagged bonds.
TEST(BeamBlockScreen, IndexAndQuietAreTheScalarRules) {
  const ThreeTypes types;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto pick = [&](double scale) -> double {
    const unsigned c = rng() % 40;
    if (c == 0) return NAN;
    if (c == 1) return -0.0;
    return scale * 1.3 * u(rng);
  };
  int quiet = 0, loud = 0, by_reason[5] = {};
  for (int round = 0; round < 2000; ++round) {
    const int n = 1 + round % BeamBlock::kSize;
    BeamBlock b;
    for (int m = 0; m < n; ++m) {
      b.type[m] = static_cast<double>(rng() % 3);
      b.max_normal[m] = pick(3.1e9);
      b.min_normal[m] = pick(3e9);
      b.axial_stress[m] = pick(3e9);
      b.shear[m] = std::abs(pick(1.5e9));
      b.disc_transverse[m] = pick(60e6);
      b.disc_shear[m] = pick(90e6);
      b.peak[m] = rng() % 8 == 0 ? 1 + 0.5 * std::abs(u(rng)) : (rng() % 2 ? 1.0 : std::abs(u(rng)));
      b.general[m] = rng() % 10 == 0 ? 1.0 : 0.0;
    }
    selectTypeConstants(b, n, types.table);
    screenBlockFailures(b, n);
    for (int m = 0; m < n; ++m) {
      const int t = static_cast<int>(b.type[m]);
      const FailureIndex f =
          types.hashin[t] ? hashinFailureIndex({b.disc_transverse[m], b.disc_shear[m]}, b.axial_stress[m], types.r[t])
                          : failureIndex(b.max_normal[m], b.axial_stress[m], b.shear[m], types.r[t]);
      ASSERT_TRUE(sameValue(b.index[m], f.value)) << b.index[m] << " against " << f.value << ", type " << t;
      const bool expected = b.general[m] == 0 && b.peak[m] <= 1 && f.value < 1 && f.compression < 1;
      ASSERT_EQ(b.quiet[m] != 0, expected) << "bond " << m << " of type " << t;
      if (expected) {
        ++quiet;
        continue;
      }
      ++loud;
      ++by_reason[b.general[m] != 0 ? 0 : b.peak[m] > 1 ? 1 : !(f.value < 1) ? 2 : !(f.compression < 1) ? 3 : 4];
    }
  }
  // Every way out of the screen occurs, and quiet bonds are common.
  EXPECT_GT(quiet, 3000);
  EXPECT_GT(loud, 3000);
  for (int reason = 0; reason < 4; ++reason) EXPECT_GT(by_reason[reason], 100) << "reason " << reason;
}

}  // namespace
}  // namespace chipdem
