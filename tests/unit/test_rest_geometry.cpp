// Bonds share rest geometries (BondArrays::rest_geometries) only where they agree to rounding
// noise: each bond's rest state is its own to 1e-12, and a lattice needs a handful of entries.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/bond_arrays.h"
#include "engine/cutting/cutting_setup.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

TEST(RestGeometry, RoundingNoiseSharesAnEntryAndRealDifferencesDoNot) {
  BondArrays b;
  const double L = 7e-6, c = std::cos(0.3), s = std::sin(0.3);
  b.add(0, 1, BondType::Fibre, L, c, s);
  b.add(1, 2, BondType::Fibre, L * (1 + 3e-16), c + 2e-16, s - 1e-16);  // rounding noise
  b.add(2, 3, BondType::Fibre, L * (1 + 1e-9), c, s);                   // 1e-9 longer
  b.add(3, 4, BondType::Fibre, L, std::cos(0.3 + 1e-9), std::sin(0.3 + 1e-9));  // turned 1e-9 rad
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b.rest_geometry[1], b.rest_geometry[0]);
  EXPECT_NE(b.rest_geometry[2], b.rest_geometry[0]);
  EXPECT_NE(b.rest_geometry[3], b.rest_geometry[0]);
  EXPECT_EQ(b.rest_geometries.size(), 3u);
  EXPECT_EQ(b.rest(2).length, L * (1 + 1e-9));  // a bond's own value when it has its own entry
}

TEST(RestGeometry, APackingWithoutRepeatsKeepsEveryBondsOwnGeometry) {
  BondArrays b;
  const std::size_t n = 3 * BondArrays::kSearchedRestGeometries;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 0.01 * static_cast<double>(k);
    b.add(0, 1, BondType::Matrix, 1e-6 * (1 + 1e-3 * static_cast<double>(k)), std::cos(angle), std::sin(angle));
  }
  ASSERT_EQ(b.rest_geometries.size(), n);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(b.rest(k).length, 1e-6 * (1 + 1e-3 * static_cast<double>(k)));
}

// The default specimen: every bond's shared rest state is its initial geometry to 1e-12 (length
// relative, direction absolute), and the table is tiny.
TEST(RestGeometry, TheDefaultLatticeNeedsAFewEntriesWithinTheTolerance) {
  const CuttingSetup setup = buildCuttingSetup(loadScene(SceneSources{}));
  const ParticleArrays& p = setup.world.particles;
  const BondArrays& b = setup.world.bonds;
  ASSERT_GT(b.size(), 1000u);
  EXPECT_EQ(b.rest_geometries.size(), 3u);  // a triangular lattice: one length, three directions
  double worst_length = 0, worst_dir = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double dx = p.x[b.j[k]] - p.x[b.i[k]], dy = p.y[b.j[k]] - p.y[b.i[k]];
    const double L = std::hypot(dx, dy);
    worst_length = std::max(worst_length, std::abs(b.rest(k).length - L) / L);
    worst_dir = std::max({worst_dir, std::abs(b.rest(k).dir_x - dx / L), std::abs(b.rest(k).dir_y - dy / L)});
  }
  EXPECT_LE(worst_length, 2 * BondArrays::kSharedRestTolerance);
  EXPECT_LE(worst_dir, 2 * BondArrays::kSharedRestTolerance);
}

}  // namespace
}  // namespace chipdem
