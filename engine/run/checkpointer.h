#pragma once
// The checkpointer: DIR/checkpoint.h5 (engine/io/checkpoint.h) every checkpoint interval of
// simulated time, or of wall time (looked at every 256 steps), and on a stop; never after the
// last step, nor after the step whose sample resolved the steady force (the cut ends there, and
// a checkpoint past its stop would let a resumed run cut on).
#include <string>

#include "engine/io/checkpoint.h"
#include "engine/run/force_sampler.h"
#include "engine/run/run_clock.h"
#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"
#include "engine/run/steady_force_stop.h"

namespace chipdem {

class Checkpointer : public RunObserver {
 public:
  // checkpoint_steps 0: none by simulated time; wall_interval_s 0: none by wall time.
  Checkpointer(const RunContext& run, const ForceSampler& forces, const SteadyForceStop& stop, const RunClock& clock,
               CheckpointHeader header, std::string path, long checkpoint_steps, double wall_interval_s);
  bool due(long steps) const override;
  void act() override { write(); }
  void write();

 private:
  static constexpr Trigger kWallClockLook{256, 1};

  const RunContext& run_;
  const ForceSampler& forces_;
  const SteadyForceStop& stop_;
  const RunClock& clock_;
  CheckpointHeader header_;
  std::string path_;
  double wall_interval_s_;
  RunClock::Clock::time_point last_written_;  // or the run's start
};

}  // namespace chipdem
