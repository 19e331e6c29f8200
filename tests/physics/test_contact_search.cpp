// The linked-cell search finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <random>

#include "engine/geometry/cell_list.h"

namespace chipdem {
namespace {

struct Packing {
  chipdem::StaggeredVector<double> x, y, r;
};

Packing randomPacking(int n, double box, double r_lo, double r_hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, box), rad(r_lo, r_hi);
  Packing p;
  for (int k = 0; k < n; ++k) {
    p.x.push_back(pos(rng));
    p.y.push_back(pos(rng));
    p.r.push_back(rad(rng));
  }
  return p;
}

void expectSamePairs(const Packing& p, double skin) {
  const auto cells = findPairsLinkedCell(p.x, p.y, p.r, skin);
  const auto brute = findPairsBruteForce(p.x, p.y, p.r, skin);
  ASSERT_EQ(cells.size(), brute.size());
  for (std::size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(cells[k].i, brute[k].i);
    EXPECT_EQ(cells[k].j, brute[k].j);
  }
}

TEST(LinkedCell, MatchesBruteForceOnRandomPackings) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Packing p = randomPacking(1500, 1e-3, 3e-6, 1e-5, seed);
    expectSamePairs(p, 2e-6);
  }
}

TEST(LinkedCell, MatchesBruteForceWithFarOutliers) {
  // A few particles far away make the grid coarsen; the answer must not change.
  Packing p = randomPacking(800, 2e-4, 3e-6, 4e-6, 9);
  p.x.push_back(5.0);
  p.y.push_back(-3.0);
  p.r.push_back(4e-6);
  p.x.push_back(5.0 + 7e-6);
  p.y.push_back(-3.0);
  p.r.push_back(4e-6);
  expectSamePairs(p, 1e-6);
  const auto pairs = findPairsLinkedCell(p.x, p.y, p.r, 1e-6);
  EXPECT_FALSE(pairs.empty());
}

TEST(LinkedCell, FilterDropsExactlyThePairsItRejects) {
  // The pair list leaves bonded pairs out through the filter: the rest must be untouched.
  const Packing p = randomPacking(1200, 1e-3, 3e-6, 1e-5, 4);
  const auto keep = [](std::int32_t i, std::int32_t j) { return (i + 3 * j) % 5 != 0; };
  const auto filtered = findPairsLinkedCell(p.x, p.y, p.r, 2e-6, keep);
  std::vector<CandidatePair> expected;
  for (const CandidatePair& q : findPairsBruteForce(p.x, p.y, p.r, 2e-6))
    if (keep(q.i, q.j)) expected.push_back(q);
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(filtered.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(filtered[k].i, expected[k].i);
    EXPECT_EQ(filtered[k].j, expected[k].j);
  }
}

TEST(LinkedCell, RangesOfOneGridJoinedInOrderGiveTheWholeSearch) {
  // A team's threads each search their own range of particles in one grid (the contact list's
  // rebuild): joined in range order, any split must give the brute-force list.
  const Packing p = randomPacking(1500, 1e-3, 3e-6, 1e-5, 6);
  const auto brute = findPairsBruteForce(p.x, p.y, p.r, 2e-6);
  CellGrid grid;
  grid.build(p.x, p.y, p.r, 2e-6);
  const auto all = [](std::int32_t, std::int32_t) { return true; };
  const std::vector<std::vector<long>> splits = {{0, 1500}, {0, 750, 1500}, {0, 1, 999, 1000, 1500}, {0, 0, 1500, 1500}};
  for (const auto& bounds : splits) {
    std::vector<CandidatePair> joined;
    std::vector<std::int32_t> scratch;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) grid.appendPairs(bounds[k], bounds[k + 1], all, joined, scratch);
    ASSERT_EQ(joined.size(), brute.size()) << bounds.size() - 1 << " ranges";
    for (std::size_t k = 0; k < brute.size(); ++k) {
      EXPECT_EQ(joined[k].i, brute[k].i);
      EXPECT_EQ(joined[k].j, brute[k].j);
    }
  }
}

}  // namespace
}  // namespace chipdem
