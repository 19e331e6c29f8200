// The steady-force stop (probes.target_standard_error) in real cuts: the step it falls on is the
// same for a run interrupted and resumed from its checkpoints (also when the stop request comes
// on the very step of the stop), and on two threads as on one; the summary's statistics are
// those of the window the stop judged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/cutting/cutting_setup.h"
#include "engine/io/run_reader.h"
#include "engine/probes/steady_state.h"
#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"
#include "tests/physics/run_test_support.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;
using test::runOptionsIn;
using test::sameBits;

// 45 deg on the preview preset, resolved to 50 % near 0.19 mm of the 0.3 mm cut (the minimum
// window, 2 depths of cut, is met from 1/6 mm on).
SceneSpec targetCut(const std::string& threads = "0") {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"specimen.fibre_orientation_deg=45", "probes.target_standard_error=0.5",
                   "output.checkpoint_interval_us=1", "numerics.threads=" + threads};
  return loadScene(src);
}

void expectSameRun(const RunOutcome& a, const RunOutcome& b) {
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.stop_reason, b.summary.stop_reason);
  EXPECT_EQ(a.summary.steady_window_to_mm, b.summary.steady_window_to_mm);
  EXPECT_EQ(a.summary.mean_F_c_N_per_mm, b.summary.mean_F_c_N_per_mm);
  EXPECT_EQ(a.summary.mean_F_t_N_per_mm, b.summary.mean_F_t_N_per_mm);
  EXPECT_EQ(a.summary.sem_F_c_N_per_mm, b.summary.sem_F_c_N_per_mm);
  EXPECT_EQ(a.summary.sem_F_t_N_per_mm, b.summary.sem_F_t_N_per_mm);
  EXPECT_EQ(a.summary.bonds_broken, b.summary.bonds_broken);
  EXPECT_EQ(a.summary.frames, b.summary.frames);
  io::RunReader ra(a.h5_path), rb(b.h5_path);
  const io::ForceSeries fa = ra.readForces(), fb = rb.readForces();
  EXPECT_TRUE(sameBits(fa.cut_length_mm, fb.cut_length_mm));
  EXPECT_TRUE(sameBits(fa.F_c_N_per_mm, fb.F_c_N_per_mm));
  EXPECT_TRUE(sameBits(fa.F_t_N_per_mm, fb.F_t_N_per_mm));
  ASSERT_EQ(ra.frameCount(), rb.frameCount());
  const int last = ra.frameCount() - 1;
  EXPECT_EQ(ra.readFrame(last).position_m, rb.readFrame(last).position_m);
}

TEST(TargetStop, StopsEarlyAsACompletedRunWhoseSummaryIsTheJudgedWindow) {
  const SceneSpec scene = targetCut();
  const RunOutcome run = runCut(scene, runOptionsIn(scene, "target_stop"));
  ASSERT_EQ(run.summary.status, RunStatus::Completed) << run.summary.message;
  EXPECT_EQ(run.summary.stop_reason.rfind("steady force resolved to ", 0), 0u) << run.summary.stop_reason;
  EXPECT_LT(run.summary.steps, buildCuttingSetup(scene).total_steps);
  EXPECT_LT(run.summary.steady_window_to_mm, scene.cut.cut_length_mm);
  EXPECT_GE(0.6 * run.summary.steady_window_to_mm, 2 * scene.cut.depth_of_cut_mm);
  EXPECT_EQ(run.summary.steady_window_from_mm, 0.4 * run.summary.steady_window_to_mm);
  EXPECT_LE(run.summary.force_sem_share, 0.5);
  EXPECT_LE(run.summary.sem_F_c_N_per_mm, 0.5 * std::abs(run.summary.mean_F_c_N_per_mm));
  EXPECT_LE(run.summary.sem_F_t_N_per_mm, 0.5 * std::abs(run.summary.mean_F_t_N_per_mm));
  EXPECT_FALSE(fs::exists(fs::path(run.h5_path).parent_path() / "checkpoint.h5"));

  // run.h5: the window ends at the last sample, and its statistics are the summary's.
  io::RunReader r(run.h5_path);
  const io::ForceSeries f = r.readForces();
  const io::RunSummary s = *r.readSummary();
  ASSERT_TRUE(s.steady_window_from_mm && s.steady_window_to_mm);
  EXPECT_EQ(*s.steady_window_to_mm, f.cut_length_mm.back());
  EXPECT_EQ(s.stop_reason, run.summary.stop_reason);
  EXPECT_EQ(s.sem_F_c_N_per_mm,
            batchMeansStandardError(f.cut_length_mm, f.F_c_N_per_mm, *s.steady_window_from_mm, *s.steady_window_to_mm));
  EXPECT_EQ(s.sem_F_t_N_per_mm,
            batchMeansStandardError(f.cut_length_mm, f.F_t_N_per_mm, *s.steady_window_from_mm, *s.steady_window_to_mm));
  EXPECT_EQ(s.mean_F_c_N_per_mm,
            steadyStats(f.cut_length_mm, f.F_c_N_per_mm, *s.steady_window_from_mm, *s.steady_window_to_mm).mean);
  EXPECT_GT(r.frameCount(), 1);
}

TEST(TargetStop, ResumedRunStopsAtTheSameStepAsAnUninterruptedOne) {
  const SceneSpec scene = targetCut();
  const RunOutcome full = runCut(scene, runOptionsIn(scene, "target_full"));
  ASSERT_EQ(full.summary.status, RunStatus::Completed) << full.summary.message;
  ASSERT_FALSE(full.summary.stop_reason.empty());
  const long stop = full.summary.steps;
  // Interrupted halfway, then again a few samples before the stop (the window long enough to be
  // judged, not yet resolved), then resumed to the end.
  const long sample_steps = std::lround(scene.output.force_sample_interval_us * 1e-6 / full.summary.time_step_s);
  RunOptions opt = runOptionsIn(scene, "target_resumed");
  for (const long at : {stop / 2, stop - 5 * sample_steps - 7}) {
    opt.stop_after_steps = at;
    const RunOutcome part = runCut(scene, opt);
    ASSERT_EQ(part.summary.status, RunStatus::Interrupted) << part.summary.message;
    EXPECT_EQ(part.summary.steps, at);
    EXPECT_TRUE(part.summary.stop_reason.empty());
    opt.resume = true;
  }
  opt.stop_after_steps = 0;
  const RunOutcome resumed = runCut(scene, opt);
  ASSERT_EQ(resumed.summary.status, RunStatus::Completed) << resumed.summary.message;
  expectSameRun(full, resumed);

  // A stop request on the step the force is resolved on: the run completes there.
  RunOptions same = runOptionsIn(scene, "target_request_at_stop");
  same.stop_after_steps = stop;
  const RunOutcome at_stop = runCut(scene, same);
  EXPECT_EQ(at_stop.summary.status, RunStatus::Completed) << at_stop.summary.message;
  expectSameRun(full, at_stop);
}

TEST(TargetStop, TwoThreadsStopAtTheSameStepAsOne) {
  const SceneSpec one = targetCut("1"), two = targetCut("2");
  const RunOutcome a = runCut(one, runOptionsIn(one, "target_one_thread"));
  const RunOutcome b = runCut(two, runOptionsIn(two, "target_two_threads"));
  ASSERT_EQ(a.summary.status, RunStatus::Completed) << a.summary.message;
  ASSERT_EQ(b.summary.status, RunStatus::Completed) << b.summary.message;
  EXPECT_EQ(b.summary.max_threads, 2);
  ASSERT_FALSE(a.summary.stop_reason.empty());
  expectSameRun(a, b);
}

}  // namespace
}  // namespace chipdem
