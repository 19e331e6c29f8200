// The team's split of the force phase follows the threads' measured rates: equal rates keep the
// equal split, a thread half as fast ends with a third of the items, one slow step moves the
// split little, and the chunks always tile [0, n) in thread order.
#include <gtest/gtest.h>

#include <vector>

#include "engine/team/force_balancer.h"

namespace chipdem {
namespace {

// The seconds each thread takes for its share when thread t does `rate[t]` of all items per second.
std::vector<double> timesFor(const ForceBalancer& b, const std::vector<double>& rate) {
  std::vector<double> s(rate.size());
  const int threads = static_cast<int>(rate.size());
  for (int t = 0; t < threads; ++t) {
    long lo, hi;
    b.chunkOf(1000000, t, threads, lo, hi);
    s[t] = static_cast<double>(hi - lo) / 1e6 / rate[t];
  }
  return s;
}

double shareOf(const ForceBalancer& b, int t, int threads) {
  long lo, hi;
  b.chunkOf(1000000, t, threads, lo, hi);
  return static_cast<double>(hi - lo) / 1e6;
}

TEST(ForceBalancer, EqualSplitUntilMeasured) {
  const ForceBalancer b;
  EXPECT_DOUBLE_EQ(shareOf(b, 0, 2), 0.5);
  EXPECT_NEAR(shareOf(b, 1, 3), 1.0 / 3, 1e-6);
}

TEST(ForceBalancer, EqualRatesKeepTheEqualSplit) {
  ForceBalancer b;
  for (int step = 0; step < 200; ++step) b.update(2, timesFor(b, {1, 1}));
  EXPECT_NEAR(shareOf(b, 0, 2), 0.5, 1e-6);
}

TEST(ForceBalancer, AThreadHalfAsFastEndsWithAThird) {
  ForceBalancer b;
  for (int step = 0; step < 200; ++step) b.update(2, timesFor(b, {1, 2}));
  EXPECT_NEAR(shareOf(b, 0, 2), 1.0 / 3, 1e-3);
  EXPECT_NEAR(shareOf(b, 1, 2), 2.0 / 3, 1e-3);
  // Three threads, the last twice as fast: 1/4, 1/4, 1/2.
  ForceBalancer c;
  for (int step = 0; step < 300; ++step) c.update(3, timesFor(c, {1, 1, 2}));
  EXPECT_NEAR(shareOf(c, 2, 3), 0.5, 1e-3);
}

TEST(ForceBalancer, OneDescheduledStepMovesTheSplitLittle) {
  ForceBalancer b;
  b.update(2, {1e-4, 1e-2});  // thread 1 lost a timeslice: 100 times slower this step
  EXPECT_GT(shareOf(b, 1, 2), 0.45);
  for (int step = 0; step < 200; ++step) b.update(2, timesFor(b, {1, 1}));
  EXPECT_NEAR(shareOf(b, 1, 2), 0.5, 1e-3);  // and it comes back
}

TEST(ForceBalancer, NoThreadIsStarvedAndChunksTileTheRange) {
  ForceBalancer b;
  for (int step = 0; step < 500; ++step) b.update(3, timesFor(b, {1, 1000, 1}));
  EXPECT_GE(shareOf(b, 0, 3), 0.25 / 3 - 1e-6);
  EXPECT_GE(shareOf(b, 2, 3), 0.25 / 3 - 1e-6);
  for (const long n : {0L, 1L, 7L, 1000L}) {
    long expect_lo = 0;
    for (int t = 0; t < 3; ++t) {
      long lo, hi;
      b.chunkOf(n, t, 3, lo, hi);
      EXPECT_EQ(lo, expect_lo);
      EXPECT_LE(lo, hi);
      expect_lo = hi;
    }
    EXPECT_EQ(expect_lo, n);
  }
}

TEST(ForceBalancer, AStepWithoutATimeKeepsTheSplit) {
  ForceBalancer b;
  for (int step = 0; step < 50; ++step) b.update(2, timesFor(b, {1, 2}));
  const double before = shareOf(b, 0, 2);
  b.update(2, {0.0, 1e-3});
  EXPECT_DOUBLE_EQ(shareOf(b, 0, 2), before);
}

}  // namespace
}  // namespace chipdem
