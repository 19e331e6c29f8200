#include "engine/run/time_step.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

CriticalStep criticalTimeStep(const World& w, int contact_coordination) {
  const ParticleArrays& p = w.particles;
  const BondArrays& b = w.bonds;
  CriticalStep out{0, 0, -1};
  double best_dt = 0;
  bool first = true;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.clamped[q]) continue;
    const double m = p.mass[q], r = p.radius[q];
    const double inertia = 0.5 * m * r * r;
    const double coupling = std::sqrt(m * inertia);
    double row_t = 0, row_r = 0;    // Gershgorin row sums of M^-1/2 K M^-1/2
    double damp_t = 0, damp_r = 0;  // the same for the bonds' damping matrix tau K
    for (std::int32_t e = w.bond_offset[q]; e < w.bond_offset[q + 1]; ++e) {
      const std::int32_t k = w.bond_incidence[e] >> 1;
      const BeamSection& s = b.sections[b.type[k]];
      const double L = b.rest(k).length;
      const double ka = s.youngs_modulus * s.area() / L;
      const double ei = s.youngs_modulus * s.secondMoment();
      const double ks = 12 * ei / (L * L * L), kc = 6 * ei / (L * L), kr = ei / L;
      // Own and neighbour entries (neighbour of like mass), axial and shear bounded jointly.
      const double bond_t = 2 * (ka + ks) / m + 2 * kc / coupling;
      const double bond_r = (4 + 2) * kr / inertia + 2 * kc / coupling;
      const double tau = b.damping_time_by_type[b.type[k]];
      row_t += bond_t;
      row_r += bond_r;
      damp_t += tau * bond_t;
      damp_r += tau * bond_r;
    }
    ContactParams c = w.particle_contact;  // the stiffest of the contact laws in use
    for (const ContactParams& crack : w.crack_contact) {
      c.normal_stiffness = std::max(c.normal_stiffness, crack.normal_stiffness);
      c.tangential_stiffness = std::max(c.tangential_stiffness, crack.tangential_stiffness);
    }
    row_t += contact_coordination * 2 * (c.normal_stiffness + c.tangential_stiffness) / m;
    row_r += contact_coordination * 2 * c.tangential_stiffness * r * r / inertia;
    if (w.tool.shape) {
      const ContactParams& t = w.tool.contact;
      row_t += (t.normal_stiffness + t.tangential_stiffness) / m;
      row_r += t.tangential_stiffness * r * r / inertia;
    }
    // A damped mode of frequency omega and ratio zeta = c / (2 omega) is stable for
    // dt <= (2 / omega) (sqrt(1 + zeta^2) - zeta); bound omega^2 and c by the row sums.
    for (const auto [row, damp] : {std::pair{row_t, damp_t}, std::pair{row_r, damp_r}}) {
      if (row <= 0) continue;
      const double omega = std::sqrt(row), zeta = 0.5 * damp / omega;
      const double dt = 2.0 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
      if (first || dt < best_dt) {
        best_dt = dt;
        first = false;
        out.omega_max = omega;
        out.limiting_particle = static_cast<long>(q);
      }
    }
  }
  out.time_step = best_dt;
  return out;
}

}  // namespace chipdem
