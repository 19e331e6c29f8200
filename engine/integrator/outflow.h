#pragma once
// The outflow boundary of a run's domain (engine/integrator/domain.h), an open boundary: a disc that
// crosses it leaves the model for good. Its kinetic energy, and the energy of the bonds and
// contacts it is cut from, are booked as carried out, and so are its mass and momentum, so the
// energy balance and the momentum account still close. Brittle failure flings fragments out
// (fibre recoil); a disc crossing faster than the ejection-speed bound cannot come from bond
// release and stops the run as numerical. Applied at every neighbour-list build, so a disc is
// at most half the skin beyond the boundary when it goes.
#include <limits>

#include "engine/integrator/domain.h"

namespace chipdem {

struct OutflowBoundary {
  bool enabled = false;
  Domain domain;
  double speed_bound = std::numeric_limits<double>::infinity();  // m/s, ejectionSpeedBound
};

// What has left through the boundary since t = 0.
struct OutflowAccount {
  long discs = 0;
  double mass = 0;                        // kg
  double momentum_x = 0, momentum_y = 0;  // kg m/s, at the crossing
  double energy = 0;                      // J: kinetic, bond and contact energy carried out
  double fastest_speed = 0;               // m/s, of the fastest disc at its crossing
  long fastest_disc = -1, fastest_step = -1;
};

}  // namespace chipdem
