#include "engine/integrator/time_step.h"

#include <algorithm>
#include <cmath>

#include "engine/laws/contact_laws.h"

namespace chipdem {
namespace {

// The largest normal and tangential dF/d(delta) of a kind of contact, N/m.
struct ContactStiffness {
  double normal, tangential;
};

// Of the disc-disc contacts: the scene's law (hertz: at the largest overlap allowed, where
// delta / R* = f min(r_i, r_j) (r_i + r_j) / (r_i r_j) <= 2 f for any two radii) or the crack
// faces' linear springs, whichever is stiffer.
ContactStiffness stiffestDiscContact(const World& w, double max_overlap_fraction) {
  const ContactParams& c = w.particle_contact;
  ContactStiffness s = withContactLaw(w.contact_law, [&](auto law) {
    using Law = decltype(law);
    return ContactStiffness{Law::NormalPart::stiffestTangent(c, 2 * max_overlap_fraction),
                            Law::TangentialPart::stiffness(c)};
  });
  for (const ContactParams& crack : w.crack_contact) {
    s.normal = std::max(s.normal, CrackFaceNormal::stiffestTangent(crack, 2 * max_overlap_fraction));
    s.tangential = std::max(s.tangential, crack.tangential_stiffness);
  }
  return s;
}

// Of the tool's contact: a disc on a flat face, R* = r, delta / R* <= f.
ContactStiffness stiffestToolContact(const World& w, double max_overlap_fraction) {
  const ContactParams& t = w.tool.contact;
  return withContactLaw(w.contact_law, [&](auto law) {
    using Law = decltype(law);
    return ContactStiffness{Law::NormalPart::stiffestTangent(t, max_overlap_fraction),
                            Law::TangentialPart::stiffness(t)};
  });
}

}  // namespace

CriticalStep criticalTimeStep(const World& w, int contact_coordination, double max_overlap_fraction) {
  const ContactStiffness contact = stiffestDiscContact(w, max_overlap_fraction);
  const ContactStiffness tool = stiffestToolContact(w, max_overlap_fraction);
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
    row_t += contact_coordination * 2 * (contact.normal + contact.tangential) / m;
    row_r += contact_coordination * 2 * contact.tangential * r * r / inertia;
    if (w.tool.shape) {
      row_t += (tool.normal + tool.tangential) / m;
      row_r += tool.tangential * r * r / inertia;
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
