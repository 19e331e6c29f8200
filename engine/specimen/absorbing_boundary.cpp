#include "engine/specimen/absorbing_boundary.h"

#include <cmath>
#include <stdexcept>

namespace chipdem {

namespace {

// k e e^T.
Sym2 along(const Vec2& e, double k) { return {k * e.x() * e.x(), k * e.x() * e.y(), k * e.y() * e.y()}; }

}  // namespace

void addAbsorbingSide(World& w, const BoundarySide& side, double spring_distance) {
  if (!(spring_distance > 0)) throw std::invalid_argument("absorbing side: spring distance must be > 0");
  const ParticleArrays& p = w.particles;
  for (std::size_t q = 0; q < side.size(); ++q) {
    const std::int32_t i = side.discs[q];
    const BeamSection& s = w.bonds.sections[static_cast<int>(side.types[q])];
    const double length = 2 * p.radius[i];  // the lattice spacing
    const double k = s.youngs_modulus * s.area() / length;  // axial
    const double kt = 12 * s.youngs_modulus * s.secondMoment() / (length * length * length);  // ends held
    const Sym2 za = along(side.directions[q], std::sqrt(k * p.mass[i]));
    const Sym2 zt = along(perp(side.directions[q]), std::sqrt(kt * p.mass[i]));
    w.boundary.add(i, p.x[i], p.y[i], Sym2{za.xx + zt.xx, za.xy + zt.xy, za.yy + zt.yy},
                   along(side.directions[q], k * length / spring_distance));
  }
}

}  // namespace chipdem
