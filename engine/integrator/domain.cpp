#include "engine/integrator/domain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/world/world.h"

namespace chipdem {

double recoilSpeed(const BeamSection& s, double rest_length, double disc_mass) {
  const double stress = std::max(s.tensile_strength, s.compressive_strength);
  return stress * std::sqrt(s.area() * rest_length / (s.youngs_modulus * disc_mass));
}

double ejectionSpeedBound(const World& w, double cutting_speed) {
  const BondArrays& b = w.bonds;
  const auto& m = w.particles.mass;
  double recoil = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    recoil = std::max(recoil, recoilSpeed(b.sections[b.type[k]], b.rest(k).length,
                                          std::min(m[b.i[k]], m[b.j[k]])));
  return 2 * recoil + 2 * cutting_speed;
}

std::string describeEscape(const ParticleArrays& p, long disc, const Domain& d) {
  std::ostringstream s;
  s.precision(3);
  s << "disc " << disc << " left the domain x [" << d.lo.x() * 1e3 << ", " << d.hi.x() * 1e3
    << "] mm, y [" << d.lo.y() * 1e3 << ", " << d.hi.y() * 1e3 << "] mm at (" << p.x[disc] * 1e3
    << ", " << p.y[disc] * 1e3 << ") mm moving at " << std::hypot(p.vx[disc], p.vy[disc])
    << " m/s";
  return s.str();
}

}  // namespace chipdem
