// Simulation::applyOutflowBoundary (engine/integrator/outflow.h): sequential, in index order, so the
// result does not depend on the thread count.
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/integrator/diagnostics.h"
#include "engine/integrator/simulation.h"

namespace chipdem {
namespace {

std::vector<std::int32_t> discsOutside(const ParticleArrays& p, const Domain& d) {
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.asleep[i] != kLeftDomain && !d.contains(p.x[i], p.y[i]))
      out.push_back(static_cast<std::int32_t>(i));
  return out;
}

}  // namespace

long Simulation::applyOutflowBoundary() {
  const long gone = takeOutDiscsOutside();
  if (gone == 0) return 0;
  rebuildPairs();
  rebuildToolCandidates();
  computeForcesInPlace();  // without the discs gone
  return gone;
}

long Simulation::takeOutDiscsOutside() {
  const OutflowBoundary& boundary = params_.outflow;
  if (!boundary.enabled) return 0;
  ParticleArrays& p = w_.particles;
  const std::vector<std::int32_t> leaving = discsOutside(p, boundary.domain);
  if (leaving.empty()) return 0;
  for (const std::int32_t i : leaving) {
    const double speed = std::hypot(p.vx[i], p.vy[i]);
    if (speed > state_.outflow.fastest_speed) {
      state_.outflow.fastest_speed = speed;
      state_.outflow.fastest_disc = i;
      state_.outflow.fastest_step = state_.steps;
    }
    if (speed > boundary.speed_bound) {  // faster than bond release can throw it: numerical
      std::ostringstream s;
      s.precision(3);
      s << describeEscape(p, i, boundary.domain) << ", above the bound of " << boundary.speed_bound
        << " m/s for ejection by brittle failure: numerical, outside the stable region"
           " (docs/accuracy.md)";
      throw SimulationError(state_.steps, i, s.str());
    }
  }
  // What the leaving discs carry out: the stored energy that goes with them (kinetic, and the
  // bonds and contacts they are cut from), as the difference it makes to the stored total.
  const double stored_before = energy().stored();
  BondArrays& b = w_.bonds;
  for (const std::int32_t i : leaving) {
    if (!p.clamped[i]) {
      state_.outflow.mass += p.mass[i];
      state_.outflow.momentum_x += p.mass[i] * p.vx[i];
      state_.outflow.momentum_y += p.mass[i] * p.vy[i];
    }
    ++state_.outflow.discs;
    p.asleep[i] = kLeftDomain;
    p.vx[i] = p.vy[i] = p.omega[i] = 0;
    p.fx[i] = p.fy[i] = p.torque[i] = 0;
    w_.tool.spring[i] = 0;
    for (std::int32_t e = w_.bond_offset[i]; e < w_.bond_offset[i + 1]; ++e) {
      const std::int32_t k = w_.bond_incidence[e] >> 1;
      if (b.broken[k]) continue;
      b.broken[k] = BondArrays::kBroken;
      b.addFailure(k, FailureMode::Outflow, state_.time, {0, 0, b.damage[k], std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
    }
  }
  state_.outflow.energy += stored_before - energy().stored();
  buildActiveSets(w_, active_);
  return static_cast<long>(leaving.size());
}

}  // namespace chipdem
