#pragma once
// The progress line (progress.h) every 256 steps: step, simulated time, cut length, last F_c.
#include <sstream>

#include "engine/run/force_sampler.h"
#include "engine/run/progress.h"
#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"

namespace chipdem {

class ProgressReporter : public RunObserver {
 public:
  ProgressReporter(const RunContext& run, const ForceSampler& forces, bool enabled)
      : RunObserver(Trigger{256, 1}), run_(run), forces_(forces), line_(enabled) {}
  void act() override {
    const long total = run_.setup.total_steps;
    std::ostringstream s;
    s.precision(3);
    s << "step " << run_.sim.steps() << "/" << total << "  t = " << run_.sim.time() * 1e6
      << " us  cut = " << run_.cutLength() * 1e3 << " mm  F_c = " << forces_.lastF_c() << " N/mm";
    line_.update(double(run_.sim.steps() - 1) / total, s.str());
  }
  void finish() { line_.finish(); }

 private:
  const RunContext& run_;
  const ForceSampler& forces_;
  ProgressLine line_;
};

}  // namespace chipdem
