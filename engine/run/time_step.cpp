#include "engine/run/time_step.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

CriticalStep criticalTimeStep(const World& w, int contact_coordination) {
  const ParticleArrays& p = w.particles;
  const BondArrays& b = w.bonds;
  CriticalStep out{0, 0, -1};
  double worst_sq = 0;
  double max_damping_time = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.clamped[q]) continue;
    const double m = p.mass[q], r = p.radius[q];
    const double inertia = 0.5 * m * r * r;
    const double coupling = std::sqrt(m * inertia);
    double row_t = 0, row_r = 0;  // Gershgorin row sums, translation and rotation
    for (std::int32_t e = w.bond_offset[q]; e < w.bond_offset[q + 1]; ++e) {
      const std::int32_t k = w.bond_incidence[e] >> 1;
      const BeamSection& s = b.sections[b.type[k]];
      const double L = b.rest_length[k];
      const double ka = s.youngs_modulus * s.area() / L;
      const double ei = s.youngs_modulus * s.secondMoment();
      const double ks = 12 * ei / (L * L * L), kc = 6 * ei / (L * L), kr = ei / L;
      // Own and neighbour entries (neighbour of like mass), axial and shear bounded jointly.
      row_t += 2 * (ka + ks) / m + 2 * kc / coupling;
      row_r += (4 + 2) * kr / inertia + 2 * kc / coupling;
      const double tau = b.damping_time_by_type[b.type[k]];
      max_damping_time = std::max(max_damping_time, tau);
    }
    const ContactParams& c = w.particle_contact;
    row_t += contact_coordination * 2 * (c.normal_stiffness + c.tangential_stiffness) / m;
    row_r += contact_coordination * 2 * c.tangential_stiffness * r * r / inertia;
    if (w.tool.shape) {
      const ContactParams& t = w.tool.contact;
      row_t += (t.normal_stiffness + t.tangential_stiffness) / m;
      row_r += t.tangential_stiffness * r * r / inertia;
    }
    const double row = std::max(row_t, row_r);
    if (row > worst_sq) { worst_sq = row; out.limiting_particle = static_cast<long>(q); }
  }
  out.omega_max = std::sqrt(worst_sq);
  if (out.omega_max <= 0) return out;
  // Stiffness-proportional damping c = tau K gives modal ratio zeta = tau omega / 2 and the
  // stability limit dt = (2 / omega) (sqrt(1 + zeta^2) - zeta).
  const double zeta = 0.5 * max_damping_time * out.omega_max;
  out.time_step = 2.0 / out.omega_max * (std::sqrt(1 + zeta * zeta) - zeta);
  return out;
}

}  // namespace chipdem
