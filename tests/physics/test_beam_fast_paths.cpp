// The bond loop's shortcuts must give the general beam law's numbers: the block of undamaged
// bonds bit for bit, the angle wrap bit for bit, the bond rotation angle within 2 ulp of
// std::atan2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/laws/beam_block.h"
#include "engine/laws/beam_bond.h"
#include "engine/world/disc_stress.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random bond states: stretch and compression, bonds turned by up to 69 degrees (beyond the
// reduction's 45), rotations up to a few radians (the wrap's general branch included), with
// damping.
BeamBondInput randomInput(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double d = kFibreDisc, bond_angle = 1.2 * u(rng);
  const Vec2 rel = d * (1 + 0.01 * u(rng)) * Vec2(std::cos(bond_angle), std::sin(bond_angle));
  const double theta_scale = u(rng) > 0 ? 0.05 : 8.0;
  return {rel, Vec2(u(rng), u(rng)), theta_scale * u(rng), theta_scale * u(rng),
          1e5 * u(rng), 1e5 * u(rng), Vec2(1, 0), d};
}

// Blocks of random bonds (every size up to a full block), each output against the general form
// at zero damage bit for bit; the bonds outside the shortcuts' ranges must be flagged.
TEST(BeamBondFastPath, BlockIsTheGeneralFormAtZeroDamage) {
  const BeamSection s = fibreSection();
  const BeamSectionConstants c(s);
  const double tau = 1e-9;
  const Vec2 fibre(std::cos(0.4), std::sin(0.4));
  std::mt19937_64 rng(6);
  int flagged = 0, compared = 0;
  for (int round = 0; round < 700; ++round) {
    const int n = 1 + round % BeamBlock::kSize;
    BeamBlock block;
    BeamBondInput in[BeamBlock::kSize];
    for (int m = 0; m < n; ++m) {
      in[m] = randomInput(rng);
      block.rx[m] = in[m].rel_position.x();
      block.ry[m] = in[m].rel_position.y();
      block.vx[m] = in[m].rel_velocity.x();
      block.vy[m] = in[m].rel_velocity.y();
      block.theta_i[m] = in[m].theta_i;
      block.theta_j[m] = in[m].theta_j;
      block.omega_i[m] = in[m].omega_i;
      block.omega_j[m] = in[m].omega_j;
      block.dir_x[m] = in[m].rest_dir.x();
      block.dir_y[m] = in[m].rest_dir.y();
      block.rest_length[m] = in[m].rest_length;
      block.axial_rigidity[m] = c.axial_rigidity;
      block.bending_rigidity[m] = c.bending_rigidity;
      block.damping_time[m] = tau;
      block.inv_area[m] = c.inv_area;
      block.bending_stress_factor[m] = c.bending_stress_factor;
      block.shear_stress_factor[m] = c.shear_stress_factor;
    }
    evaluateUndamagedBlock(block, n, fibre.x(), fibre.y());
    for (int m = 0; m < n; ++m) {
      const double rotation = std::atan2(cross(in[m].rest_dir, in[m].rel_position), in[m].rest_dir.dot(in[m].rel_position));
      const bool shortcut = std::abs(std::tan(rotation)) <= 0.99 && std::abs(in[m].theta_i - rotation) < 2.99 &&
                            std::abs(in[m].theta_j - rotation) < 2.99;
      const bool beyond = std::abs(std::tan(rotation)) > 1.01 || std::abs(in[m].theta_i - rotation) > 3.01 ||
                          std::abs(in[m].theta_j - rotation) > 3.01;
      if (beyond) {
        ASSERT_NE(block.general[m], 0.0) << m;
      }
      if (shortcut) {
        ASSERT_EQ(block.general[m], 0.0) << m;
      }
      if (block.general[m] != 0) {
        ++flagged;
        continue;
      }
      ++compared;
      const BeamBondResult g = evaluateBeamBond(in[m], s, tau);
      ASSERT_TRUE(sameBits(block.fx[m], g.force_on_j.x()) && sameBits(block.fy[m], g.force_on_j.y()));
      ASSERT_TRUE(sameBits(block.torque_i[m], g.torque_i) && sameBits(block.torque_j[m], g.torque_j));
      ASSERT_TRUE(sameBits(block.max_normal[m], g.max_normal_stress));
      ASSERT_TRUE(sameBits(block.max_normal[m], g.effective_max_normal_stress));
      ASSERT_TRUE(sameBits(block.min_normal[m], g.min_normal_stress));
      ASSERT_TRUE(sameBits(block.min_normal[m], g.effective_min_normal_stress));
      ASSERT_TRUE(sameBits(block.shear[m], g.shear_stress));
      ASSERT_TRUE(sameBits(block.shear[m], g.effective_shear_stress));
      ASSERT_TRUE(sameBits(block.dissipation_power[m], g.dissipation_power));
      const FibreFrameStress t = fibrePlaneTerm(-0.5 * in[m].rel_position, g.force_on_j, fibre);
      ASSERT_TRUE(sameBits(block.stress_transverse[m], t.transverse) && sameBits(block.stress_shear[m], t.shear));
    }
  }
  // Both kinds occur: randomInput turns half the discs by up to 8 rad.
  EXPECT_GT(flagged, 1000);
  EXPECT_GT(compared, 1000);
}

// A bond that is not finite is flagged, so the general form (and the step's NaN check) sees it.
TEST(BeamBondFastPath, BlockFlagsANonFiniteBond) {
  BeamBlock block{};
  block.rx[0] = NAN;
  block.rest_length[0] = 1e-6;
  block.dir_x[0] = 1;
  evaluateUndamagedBlock(block, 1, 1, 0);
  EXPECT_NE(block.general[0], 0.0);
}

// The general form x - 2 pi nearbyint(x / 2 pi), which wrapAngle short-cuts below |x| = 3.
double wrapReference(double x) { return x - 2 * M_PI * std::nearbyint(x / (2 * M_PI)); }

TEST(BeamBondFastPath, AngleWrapIsTheGeneralFormBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-12, 12);
  for (int n = 0; n < 100000; ++n) {
    const double x = n % 2 ? u(rng) : u(rng) * 1e-6;
    ASSERT_TRUE(sameBits(wrapAngle(x), wrapReference(x))) << x;
  }
  for (const double x : {0.0, -0.0, 3.0, -3.0, std::nextafter(3.0, 0.0), M_PI, -M_PI, 1e-300})
    EXPECT_TRUE(sameBits(wrapAngle(x), wrapReference(x))) << x;
}

double ulpsApart(double a, double b) {
  return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

// Tolerance 2 ulp of atan2's result. Below 1/8: 0.5 from the quotient y / x, 0.5 from the last
// addition, < 0.1 from the truncation and the correction term. Above, about an eighth c: the
// quotient's 0.5 ulp, and u = (t - c) / (1 + t c) to 1.5 ulp of u, which weighs at most a third
// of the result (|u| <= 1/16, atan(t) >= 1/8 - ...), the table's hi + lo to 2^-106, the sums'
// two roundings; and atan2's own rounding. Against the long-double atan2l the bound is 1.5 ulp
// (1 seen; without the table's lo part 2).
TEST(BondRotationAngle, ReductionIsWithinTwoUlpOfAtan2) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0, worst_exact = 0;
  int by_centre[9] = {};
  for (int n = 0; n < 400000; ++n) {
    // tan of the angle over the range, crowded at its edges (1/8, the centres' ties, 1) and
    // near zero, with |(x, y)| != 1.
    double t = u(rng);
    if (n % 4 == 1) t *= 1e-6;
    if (n % 4 == 2) t = std::copysign(0.125 * (1 + 1e-4 * u(rng)), t);
    if (n % 4 == 3) t = std::copysign(std::min(1.0, (1 + 2 * (n / 4 % 8)) / 16.0 * (1 + 1e-9 * u(rng))), t);
    const double angle = std::atan(t), scale = 1 + 1e-2 * u(rng);
    const double y = scale * std::sin(angle), x = scale * std::cos(angle);
    if (!(std::abs(y) <= x)) continue;
    const double k = atanEighth(std::abs(y / x));
    ASSERT_TRUE(k >= 0 && k <= 8 && k == std::floor(k)) << t;
    ++by_centre[static_cast<int>(k)];
    worst = std::max(worst, ulpsApart(bondRotationAngle(y, x), std::atan2(y, x)));
    const double exact = static_cast<double>(atan2l(static_cast<long double>(y), static_cast<long double>(x)));
    worst_exact = std::max(worst_exact, ulpsApart(bondRotationAngle(y, x), exact));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_LE(worst_exact, 1.5);
  EXPECT_GT(worst, 0.0);  // the series is in use (not atan2 itself)
  for (int k = 0; k <= 8; ++k) EXPECT_GT(by_centre[k], 1000) << "centre " << k << "/8 seldom reached";
}

// The reduction's centre is an eighth within 1/16, and at most 1/8 the series on t itself,
// whose result is then the plain series' bit for bit.
TEST(BondRotationAngle, CentreIsTheNearestEighth) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 100000; ++n) {
    const double a = u(rng), k = atanEighth(a);
    if (a <= 0.125) {
      ASSERT_EQ(k, 0.0);
      ASSERT_TRUE(sameBits(reducedAtan(-a, k, 0, 0), -atanSeries(a))) << a;
      continue;
    }
    ASSERT_LE(std::abs(a - k / 8), 1.0 / 16) << a;
    ASSERT_TRUE(k / 16 <= a && a <= k / 4) << a;  // so a - k/8 is exact (Sterbenz)
  }
  EXPECT_EQ(atanEighth(0.125), 0.0);
  EXPECT_EQ(atanEighth(1.0), 8.0);
  EXPECT_EQ(atanEighth(std::nextafter(0.125, 1.0)), 1.0);
  EXPECT_TRUE(sameBits(bondRotationAngle(-0.0, 1.0), -0.0));
  EXPECT_TRUE(sameBits(bondRotationAngle(1.0, 1.0), std::atan2(1.0, 1.0)));
}

TEST(BondRotationAngle, OutsideTheReductionsRangeItIsAtan2) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int n = 0; n < 20000; ++n) {
    const double angle = u(rng);
    if (std::abs(std::tan(angle)) <= 1.01 && std::cos(angle) > 0) continue;
    const double y = std::sin(angle), x = std::cos(angle);
    ASSERT_TRUE(sameBits(bondRotationAngle(y, x), std::atan2(y, x))) << angle;
  }
  for (const double y : {0.0, -0.0})
    EXPECT_TRUE(sameBits(bondRotationAngle(y, 1.0), std::atan2(y, 1.0)));
  EXPECT_TRUE(std::isnan(bondRotationAngle(NAN, 1.0)));
  EXPECT_TRUE(std::isnan(bondRotationAngle(0.0, NAN)));
}

}  // namespace
}  // namespace chipdem
