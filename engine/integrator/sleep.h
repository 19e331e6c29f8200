#pragma once
// Sleeping far-field particles (issue 5, "model only what a scene requires"). Discs far from
// every disturbance are frozen: not integrated, their mutual bonds and contacts not evaluated.
// An activity pass every few steps decides who sleeps; the hot loops of the step then run over
// the compacted lists of what is awake. Everything here is sequential or per element in index
// order, so the result does not depend on the thread count.
#include <cstdint>
#include <vector>

#include "engine/model/staggered_allocator.h"
#include "engine/world/world.h"

namespace chipdem {

struct SleepParams {
  bool enabled = false;
  double speed_threshold = 0;  // m/s: a disc moving faster (|v| or |omega| r) is a disturbance
  double wake_distance = 0;    // m: discs this close to a disturbance or to the tool stay awake
};

// What the step's loops visit. `all`: everything is awake and the lists are not used.
struct ActiveSets {
  bool all = true;
  std::vector<std::int32_t> particles;  // awake discs, ascending
  std::vector<std::int32_t> bonds;      // intact bonds with an awake end, ascending
  std::vector<std::int32_t> pairs;      // the pairs (PairList) with an awake end, ascending
};

// Decides who sleeps. The pass runs every interval() steps (before the step's drift).
class SleepController {
 public:
  SleepController() = default;
  // Throws std::invalid_argument when the wake distance is shorter than two interaction ranges.
  SleepController(const World& w, const SleepParams& s, double time_step);

  bool enabled() const { return params_.enabled; }
  // A disturbance crosses at most one interaction range per step (explicit integration), so
  // in interval() steps it covers at most half the wake distance: it cannot reach a sleeping
  // disc before the next pass looks again.
  long interval() const { return interval_; }

  // The activity pass: sets particles.asleep. A disc falling asleep has its velocity, spin and
  // force zeroed and its kinetic energy booked as damping (so the energy balance holds).
  // Returns true when any disc changed state. `sleeping_max_disp_sq` receives the largest
  // squared displacement since the last list build among the sleeping discs.
  bool pass(World& w, const StaggeredVector<double>& x_at_build, const StaggeredVector<double>& y_at_build,
            double& sleeping_max_disp_sq);

 private:
  SleepParams params_;
  long interval_ = 1;
  double tool_travel_ = 0;            // m the tool moves between two passes
  std::vector<std::uint8_t> hot_;     // per cell: holds a disturbance (scratch)
};

// Rebuild the lists from particles.asleep (all three, or only the pairs after a list build).
void buildActiveSets(const World& w, ActiveSets& a);
void buildActivePairs(const World& w, ActiveSets& a);

}  // namespace chipdem
