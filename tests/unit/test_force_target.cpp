// The steady-force stop rule (engine/probes/force_target.h) on synthetic force series: it stops
// at the first sample where the batch-means standard error of both means is at most the target
// share, never before the window's minimum length and sample count, and never when off; and
// probes.target_standard_error's bad values are errors naming the key, the value and the range.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/probes/force_target.h"
#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

namespace {

// A cut sampled every `step_mm` up to `length_mm`, its forces from f(cut length).
struct Series {
  std::vector<double> cut, F_c, F_t;
};

template <class Fc, class Ft>
Series sampled(double length_mm, double step_mm, Fc fc, Ft ft) {
  Series s;
  for (long k = 0; k * step_mm <= length_mm; ++k) {
    const double c = static_cast<double>(k) * step_mm;
    s.cut.push_back(c);
    s.F_c.push_back(fc(c));
    s.F_t.push_back(ft(c));
  }
  return s;
}

// The first sample (index) whose prefix of the series the rule resolves; -1: none.
long firstStop(const ForceTarget& target, const Series& s) {
  Series prefix;
  for (std::size_t k = 0; k < s.cut.size(); ++k) {
    prefix.cut.push_back(s.cut[k]);
    prefix.F_c.push_back(s.F_c[k]);
    prefix.F_t.push_back(s.F_t[k]);
    if (forceResolutionAtLastSample(target, prefix.cut, prefix.F_c, prefix.F_t).resolved) return static_cast<long>(k);
  }
  return -1;
}

ForceTarget targetOf(double share, double depth_mm = 0.05) {
  ForceTarget t;
  t.standard_error_share = share;
  t.steady_start_fraction = 0.4;
  t.depth_of_cut_mm = depth_mm;
  return t;
}

// Chip-segment-like cycles: a sawtooth of period 0.05 mm around 10 N/mm (F_c) and a sine of
// period 0.031 mm around 4 N/mm (F_t), whose batch means settle as the window grows: at 0.05 mm
// depth of cut the target 5 % is met at 0.216 mm of cut, past the minimum (1/6 mm), F_t the later.
double burstsC(double c) { return 10 + 8 * (std::fmod(c, 0.05) / 0.05 - 0.5); }
double burstsT(double c) { return 4 + 3 * std::sin(2 * M_PI * c / 0.031); }

}  // namespace

TEST(ForceTarget, StopsAtTheFirstSampleWhoseStandardErrorMeetsTheTarget) {
  const Series s = sampled(1.0, 0.0005, burstsC, burstsT);
  const ForceTarget target = targetOf(0.05);
  const long k = firstStop(target, s);
  ASSERT_GT(k, 0) << "the bursts settle within 1 mm: the test proves little otherwise";
  EXPECT_NEAR(s.cut[static_cast<std::size_t>(k)], 0.216, 1e-9);
  const std::vector<double> cut(s.cut.begin(), s.cut.begin() + k + 1), fc(s.F_c.begin(), s.F_c.begin() + k + 1),
      ft(s.F_t.begin(), s.F_t.begin() + k + 1);
  const ForceResolution at = forceResolutionAtLastSample(target, cut, fc, ft);
  EXPECT_TRUE(at.minimum_met);
  EXPECT_LE(at.sem_F_c, 0.05 * std::abs(at.F_c.mean));
  EXPECT_LE(at.sem_F_t, 0.05 * std::abs(at.F_t.mean));
  EXPECT_LE(at.sem_share, 0.05);
  // The same estimator as the summary's: batch means over [0.4 L, L].
  EXPECT_DOUBLE_EQ(at.from_mm, 0.4 * s.cut[static_cast<std::size_t>(k)]);
  EXPECT_EQ(at.sem_F_c, batchMeansStandardError(cut, fc, at.from_mm, at.to_mm));
  EXPECT_EQ(at.sem_F_t, batchMeansStandardError(cut, ft, at.from_mm, at.to_mm));
  EXPECT_EQ(at.F_c.mean, steadyStats(cut, fc, at.from_mm, at.to_mm).mean);
  // The sample before did not meet it (or not the minimum).
  const ForceResolution before = forceResolutionAtLastSample(target, {cut.begin(), cut.end() - 1},
                                                             {fc.begin(), fc.end() - 1}, {ft.begin(), ft.end() - 1});
  EXPECT_FALSE(before.resolved);
  // A tighter target stops later, a looser one no later.
  EXPECT_GT(firstStop(targetOf(0.02), s), k);
  const long loose = firstStop(targetOf(0.2), s);
  EXPECT_GT(loose, 0);
  EXPECT_LE(loose, k);
}

TEST(ForceTarget, NeverStopsBeforeTheMinimumWindow) {
  // A constant force: its standard error is 0 from the first two samples per batch on, so only
  // the minimum holds the stop back: a window of 2 depths of cut (0.1 mm at 0.05 mm depth:
  // 0.6 L >= 0.1 mm, L >= 1/6 mm) and 50 samples.
  const auto constant = [](double) { return 7.0; };
  const Series s = sampled(0.5, 0.0005, constant, constant);
  const long k = firstStop(targetOf(0.1), s);
  ASSERT_GT(k, 0);
  const double L = s.cut[static_cast<std::size_t>(k)];
  EXPECT_GE(0.6 * L, 0.1 - 1e-12);
  EXPECT_LT(0.6 * s.cut[static_cast<std::size_t>(k - 1)], 0.1);
  EXPECT_NEAR(L, 0.1 / 0.6, 0.0006);
  // With sparse samples the sample count binds: 50 in the window at 0.01 mm per sample.
  const Series sparse = sampled(2.0, 0.01, constant, constant);
  const long j = firstStop(targetOf(0.1), sparse);
  ASSERT_GT(j, 0);
  const std::vector<double> cut(sparse.cut.begin(), sparse.cut.begin() + j + 1);
  const ForceResolution at = forceResolutionAtLastSample(targetOf(0.1), cut, cut, cut);
  EXPECT_EQ(at.F_c.samples, 50);
  EXPECT_GT(0.6 * sparse.cut[static_cast<std::size_t>(j)], 0.2);  // far past the length minimum
}

TEST(ForceTarget, BothMeansMustBeResolved) {
  // F_c steady, F_t bursting around a small mean: F_t's error keeps the cut going.
  const Series s = sampled(1.0, 0.0005, [](double) { return 10.0; }, burstsT);
  const long both = firstStop(targetOf(0.05), s);
  const Series c_only = sampled(1.0, 0.0005, [](double) { return 10.0; }, [](double) { return 4.0; });
  const long steady = firstStop(targetOf(0.05), c_only);
  ASSERT_GT(steady, 0);
  EXPECT_TRUE(both < 0 || both > steady);
}

TEST(ForceTarget, OffByDefaultNeverStops) {
  const ForceTarget off;  // probes.target_standard_error = 0
  EXPECT_EQ(off.standard_error_share, 0.0);
  EXPECT_EQ(firstStop(off, sampled(1.0, 0.0005, [](double) { return 7.0; }, [](double) { return 3.0; })), -1);
  EXPECT_EQ(firstStop(off, sampled(1.0, 0.0005, burstsC, burstsT)), -1);
  EXPECT_FALSE(forceResolutionAtLastSample(targetOf(0.1), {}, {}, {}).resolved);
  EXPECT_EQ(loadScene(fromSets({})).probes.target_standard_error, 0.0);
}

TEST(ForceTarget, DescribesTheStop) {
  ForceResolution r;
  r.sem_share = 0.0962;
  r.to_mm = 0.2125;
  EXPECT_EQ(describeResolvedStop(targetOf(0.1), r),
            "steady force resolved to 9.6 % at 0.212 mm of cut (target 10 % of the mean, F_c and F_t)");
}

TEST(ForceTarget, SceneKeyRangeIsZeroToOneExcluded) {
  EXPECT_EQ(loadScene(fromSets({"probes.target_standard_error=0.1"})).probes.target_standard_error, 0.1);
  EXPECT_NO_THROW(loadScene(fromSets({"probes.target_standard_error=0"})));
  EXPECT_NO_THROW(loadScene(fromSets({"probes.target_standard_error=0.999"})));
  for (const char* bad : {"-0.1", "1", "1.5"}) {
    const std::string message = loadError(fromSets({std::string("probes.target_standard_error=") + bad}));
    EXPECT_CONTAINS(message, std::string("probes.target_standard_error = ") + bad);
    EXPECT_CONTAINS(message, "[0, 1)");
  }
  const std::string text = loadFileError("target.toml", "[probes]\ntarget_standard_error = \"ten percent\"\n");
  EXPECT_CONTAINS(text, "target.toml:2:");
  EXPECT_CONTAINS(text, "probes.target_standard_error");
  EXPECT_CONTAINS(text, "ten percent");
  const std::string nan = loadFileError("nan.toml", "[probes]\ntarget_standard_error = nan\n");
  EXPECT_CONTAINS(nan, "nan.toml:2:");
  EXPECT_CONTAINS(nan, "[0, 1)");
}
