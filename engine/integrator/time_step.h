#pragma once
// Critical time step of the explicit scheme for a bonded world.
#include "engine/world/world.h"

namespace chipdem {

struct CriticalStep {
  double time_step;       // s: 2 / omega_max, reduced for the bonds' Kelvin-Voigt damping
  double omega_max;       // rad/s: Gershgorin bound of the highest eigenfrequency
  long limiting_particle; // where the bound is reached
};

// Bound on the highest eigenfrequency from Gershgorin's theorem on M^-1/2 K M^-1/2, rows for
// translation and rotation of each free particle: bonds as built, plus `contact_coordination`
// unbonded contacts at the particle-particle stiffness and one tool contact. A contact law
// whose stiffness grows with the overlap (hertz) counts at the largest overlap the run allows,
// max_overlap_fraction of the smaller radius (numerics.max_overlap_fraction: the run stops
// beyond it), so the bound holds at every overlap the run meets.
CriticalStep criticalTimeStep(const World& world, int contact_coordination = 6,
                              double max_overlap_fraction = 1.0);

}  // namespace chipdem
