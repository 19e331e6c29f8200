#pragma once
// The steady-force stop (probes.target_standard_error): after each force sample it judges the
// samples so far by engine/probes/force_target.h and, once both steady means are resolved to the
// target, ends the cut there as a completed run. The decision is a function of the sampled
// series alone, which the checkpoint carries, so it falls on the same step for any thread count
// and for a run resumed from a checkpoint.
#include <string>

#include "engine/probes/force_target.h"
#include "engine/run/force_sampler.h"
#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"

namespace chipdem {

ForceTarget forceTargetOf(const SceneSpec& scene);

class SteadyForceStop : public RunObserver {
 public:
  // sample_steps: the force sampler's period (it acts after the sampler, on the same steps).
  SteadyForceStop(const RunContext& run, const ForceSampler& forces, long sample_steps);
  bool due(long steps) const override { return on() && RunObserver::due(steps); }
  void act() override;
  bool keepsTeam() const override { return !resolved(); }

  bool on() const { return target_.standard_error_share > 0; }
  bool resolved() const { return last_.resolved; }
  const ForceTarget& target() const { return target_; }
  // Of the last sample judged (all zero before one is).
  const ForceResolution& last() const { return last_; }
  // Why the cut ended before its length; empty unless resolved.
  std::string reason() const { return resolved() ? describeResolvedStop(target_, last_) : std::string(); }

 private:
  const ForceSampler& forces_;
  ForceTarget target_;
  ForceResolution last_;
};

}  // namespace chipdem
