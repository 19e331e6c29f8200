#pragma once
// The domain of a cutting run: the box the run models. It spans the discs at t = 0 and the
// tool at its start and end positions, grown on every side by the cut length plus the depth of
// cut (room for a chip as long as the cut and a depth thick). A disc beyond it was ejected far
// faster than the cut moves material. Brittle failure does that physically: a fibre broken at
// its strength recoils at sigma / sqrt(rho E), about 185 m/s for T300. Its edge is an outflow
// boundary (engine/integrator/outflow.h): a disc crossing it below the ejection-speed bound leaves the
// model, one above it stops the run as numerical (docs/accuracy.md, "Stable region").
#include <string>

#include "engine/model/bond_arrays.h"
#include "engine/model/particle_arrays.h"
#include "engine/model/vec2.h"

namespace chipdem {

struct World;

struct Domain {
  Vec2 lo{0, 0}, hi{0, 0};  // m
  bool contains(double x, double y) const {
    return x >= lo.x() && x <= hi.x() && y >= lo.y() && y <= hi.y();
  }
};

// The speed of a disc of `disc_mass` when the bond holding it breaks at the larger of its
// tensile and compressive strengths: a bar released from stress sigma unloads with a wave
// that leaves it moving at sigma / sqrt(rho E), rho = disc mass over bond volume A L0.
double recoilSpeed(const BeamSection& s, double rest_length, double disc_mass);

// The fastest a disc can leave by brittle failure: twice the largest recoil speed of any bond
// (two bonds of a disc released together give sqrt 2, bending at failure adds to the axial
// stress) plus twice the cutting speed (elastic rebound from the moving tool), m/s.
double ejectionSpeedBound(const World& w, double cutting_speed);

// "disc 12 left the domain x [-0.41, 0.46] mm, y [-0.08, 0.63] mm at (0.52, 0.21) mm moving at
// 310 m/s".
std::string describeEscape(const ParticleArrays& p, long disc, const Domain& d);

}  // namespace chipdem
