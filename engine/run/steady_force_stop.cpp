#include "engine/run/steady_force_stop.h"

namespace chipdem {

ForceTarget forceTargetOf(const SceneSpec& scene) {
  ForceTarget t;
  t.standard_error_share = scene.probes.target_standard_error;
  t.steady_start_fraction = scene.probes.steady_state_start_fraction;
  t.depth_of_cut_mm = scene.cut.depth_of_cut_mm;
  return t;
}

SteadyForceStop::SteadyForceStop(const RunContext& run, const ForceSampler& forces, long sample_steps)
    : RunObserver(Trigger{sample_steps}), forces_(forces), target_(forceTargetOf(run.scene)) {}

void SteadyForceStop::act() {
  const ForceSeries& s = forces_.series();
  last_ = forceResolutionAtLastSample(target_, s.cut_length_mm, s.F_c, s.F_t);
}

}  // namespace chipdem
