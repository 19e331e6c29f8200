// The thread tuner (engine/team/thread_tuner.h) on a synthetic clock: it must settle on the team
// size whose steps are cheaper, spend little time trying the other, and follow a change of load
// quickly.
#include <gtest/gtest.h>

#include "engine/team/thread_tuner.h"

namespace chipdem {
namespace {

// Steps for `seconds` of wall time; a step costs one_s on one thread and all_s on all threads.
struct Machine {
  double now = 0;
  double time_on_all = 0;
  long steps = 0, steps_on_all = 0;
  void run(ThreadTuner& t, double seconds, double one_s, double all_s) {
    const double end = now + seconds;
    while (now < end) {
      const bool all = t.threads() > 1;
      now += all ? all_s : one_s;
      time_on_all += all ? all_s : 0;
      steps_on_all += all;
      ++steps;
      t.stepDone(now);
    }
  }
};

// Measured on the 2-core machine with four other jobs: 0.3 ms a step on one thread, 35 ms on two.
constexpr double kLoadedOne = 0.3e-3, kLoadedAll = 35e-3;
// Quiet: two threads 1.5 times faster.
constexpr double kQuietOne = 15e-6, kQuietAll = 10e-6;

TEST(ThreadTuner, QuietMachineRunsOnAllThreads) {
  ThreadTuner t(2);
  Machine m;
  m.run(t, 60, kQuietOne, kQuietAll);
  EXPECT_EQ(t.threads(), 2);
  EXPECT_GT(double(m.steps_on_all) / m.steps, 0.98);
  EXPECT_NEAR(t.allThreadsShare(), double(m.steps_on_all) / m.steps, 1e-12);
}

TEST(ThreadTuner, LoadedMachineRunsOnOneAndRarelyTriesTwo) {
  ThreadTuner t(2);
  Machine m;
  m.run(t, 120, kLoadedOne, kLoadedAll);
  EXPECT_EQ(t.threads(), 1);
  EXPECT_GT(m.steps_on_all, 0);            // it keeps looking
  EXPECT_LT(m.time_on_all / m.now, 0.01);  // at under 1 % of the wall time
}

TEST(ThreadTuner, LoadArrivingMidStretchIsFollowedAtOnce) {
  ThreadTuner t(2);
  Machine m;
  m.run(t, 60, kQuietOne, kQuietAll);  // long stretches on two threads by now
  ASSERT_EQ(t.threads(), 2);
  // The stretch ends at the first dearer window (one slow step), then one trial on each team.
  Machine loaded{m.now};
  while (t.threads() == 2 && loaded.now - m.now < 10) loaded.run(t, 1e-3, kLoadedOne, kLoadedAll);
  EXPECT_EQ(t.threads(), 1);
  EXPECT_LT(loaded.now - m.now, 2 * kLoadedAll + 2 * ThreadTuner::kTrialSeconds);
  EXPECT_LE(loaded.time_on_all, 2 * kLoadedAll);
  loaded.run(t, 10, kLoadedOne, kLoadedAll);
  EXPECT_EQ(t.threads(), 1);
  // And when the load goes, two threads come back within the longest stretch.
  Machine quiet{loaded.now};
  quiet.run(t, ThreadTuner::kLongestStretchSeconds + 1, kQuietOne, kQuietAll);
  EXPECT_EQ(t.threads(), 2);
}

TEST(ThreadTuner, OneThreadNeverTries) {
  ThreadTuner t(1);
  Machine m;
  m.run(t, 1, kQuietOne, 1e-9);
  EXPECT_EQ(t.threads(), 1);
  EXPECT_EQ(m.steps_on_all, 0);
  EXPECT_EQ(t.allThreadsShare(), 0);
}

}  // namespace
}  // namespace chipdem
