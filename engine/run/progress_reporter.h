#pragma once
// The progress line (progress.h) every 256 steps: step, simulated time, cut length, last F_c and,
// with a steady-force target, how far the steady means are resolved.
#include <sstream>

#include "engine/run/force_sampler.h"
#include "engine/run/progress.h"
#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"
#include "engine/run/steady_force_stop.h"

namespace chipdem {

class ProgressReporter : public RunObserver {
 public:
  ProgressReporter(const RunContext& run, const ForceSampler& forces, const SteadyForceStop& target, bool enabled)
      : RunObserver(Trigger{256, 1}), run_(run), forces_(forces), target_(target), line_(enabled) {}
  void act() override {
    const long total = run_.setup.total_steps;
    std::ostringstream s;
    s.precision(3);
    s << "step " << run_.sim.steps() << "/" << total << "  t = " << run_.sim.time() * 1e6
      << " us  cut = " << run_.cutLength() * 1e3 << " mm  F_c = " << forces_.lastF_c() << " N/mm";
    if (target_.on() && target_.last().minimum_met) s << "  sem " << 100 * target_.last().sem_share << " %";
    line_.update(double(run_.sim.steps() - 1) / total, s.str());
  }
  void finish() { line_.finish(); }

 private:
  const RunContext& run_;
  const ForceSampler& forces_;
  const SteadyForceStop& target_;
  ProgressLine line_;
};

}  // namespace chipdem
