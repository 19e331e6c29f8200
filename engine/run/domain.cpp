#include "engine/run/domain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/run/cutting_setup.h"
#include "engine/run/world.h"

namespace chipdem {

Domain cuttingDomain(const CuttingSetup& setup) {
  const World& w = setup.world;
  const CuttingGeometry& g = setup.geometry;
  Domain d{Vec2::Constant(1e300), Vec2::Constant(-1e300)};
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    d.lo = d.lo.cwiseMin(Vec2(w.particles.x[i], w.particles.y[i]));
    d.hi = d.hi.cwiseMax(Vec2(w.particles.x[i], w.particles.y[i]));
  }
  if (w.tool.shape) {
    const Vec2 travel(g.cutting_speed * setup.params.time_step * setup.total_steps, 0);
    for (const Vec2& at : {Vec2(w.tool.position), Vec2(w.tool.position + travel)}) {
      d.lo = d.lo.cwiseMin(at + w.tool.shape->boundsMin());
      d.hi = d.hi.cwiseMax(at + w.tool.shape->boundsMax());
    }
  }
  const double margin = g.cut_length + g.depth_of_cut;
  d.lo -= Vec2::Constant(margin);
  d.hi += Vec2::Constant(margin);
  return d;
}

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
