// The per-disc and per-bond arrays' allocator (engine/model/staggered_allocator.h): large
// arrays start on distinct cache lines of a page, and behave as any std::vector.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <set>
#include <vector>

#include "engine/model/staggered_allocator.h"

namespace chipdem {
namespace {

constexpr std::size_t kPage = StaggeredAllocator<double>::kPage;
constexpr std::size_t kLine = StaggeredAllocator<double>::kLine;
constexpr std::size_t kLarge = 2 * StaggeredAllocator<double>::kStaggeredFrom / sizeof(double);

std::size_t pageOffset(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kPage; }

TEST(StaggeredAllocator, LargeArraysStartOnDistinctLinesOfAPage) {
  // 63 arrays allocated in a row: each on a line of its own within the page (no two alike),
  // none at the page's start (where glibc would put them all).
  std::vector<StaggeredVector<double>> arrays;
  std::set<std::size_t> offsets;
  for (int k = 0; k < 63; ++k) {
    arrays.emplace_back(kLarge, 1.0);
    const std::size_t offset = pageOffset(arrays.back().data());
    EXPECT_EQ(offset % kLine, 0u) << "array " << k;
    EXPECT_NE(offset, 0u) << "array " << k;
    offsets.insert(offset);
  }
  EXPECT_EQ(offsets.size(), 63u);
}

TEST(StaggeredAllocator, MixedElementTypesAreStaggeredToo) {
  StaggeredVector<std::int32_t> i(kLarge), j(kLarge);
  StaggeredVector<std::uint8_t> flags(8 * kLarge);
  const std::set<std::size_t> offsets = {pageOffset(i.data()), pageOffset(j.data()), pageOffset(flags.data())};
  EXPECT_EQ(offsets.size(), 3u);
}

TEST(StaggeredAllocator, KeepsTheContentsThroughGrowthCopyAndRelease) {
  // Small to large by push_back (the heap's path, then the staggered one, then freed), a copy
  // and a shrink back below the threshold: the values are the vector's as with std::allocator.
  StaggeredVector<double> v;
  std::vector<double> expected;
  for (std::size_t k = 0; k < 3 * kLarge; ++k) {
    v.push_back(0.5 * static_cast<double>(k));
    expected.push_back(0.5 * static_cast<double>(k));
  }
  EXPECT_TRUE(std::equal(v.begin(), v.end(), expected.begin(), expected.end()));
  StaggeredVector<double> copy = v;
  EXPECT_NE(pageOffset(copy.data()), pageOffset(v.data()));
  EXPECT_TRUE(std::equal(copy.begin(), copy.end(), expected.begin(), expected.end()));
  copy.resize(10);
  copy.shrink_to_fit();
  EXPECT_EQ(std::accumulate(copy.begin(), copy.end(), 0.0), 22.5);
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(v.capacity(), 0u);
}

}  // namespace
}  // namespace chipdem
