#pragma once
// The seed paper's normal law (Iliescu et al. 2010): a linear spring and a dashpot,
// F_n = K delta + 2 alpha sqrt(K M_eq) d(delta)/dt, repulsive only; the spring bilinear where
// ContactParams has a knee (crack faces). Crack faces always use it, whatever the scene's law.
#include <algorithm>
#include <cmath>

#include "engine/laws/contact_params.h"

namespace chipdem {

// Elastic normal force and energy of the (bi)linear spring at overlap delta > 0.
inline double normalSpringForce(double delta, const ContactParams& p) {
  if (delta <= p.knee_overlap) return p.soft_normal_stiffness * delta;
  return p.normal_stiffness * (delta - p.knee_overlap) + p.soft_normal_stiffness * p.knee_overlap;
}
inline double normalSpringEnergy(double delta, const ContactParams& p) {
  if (delta <= p.knee_overlap) return 0.5 * p.soft_normal_stiffness * delta * delta;
  const double knee_force = p.soft_normal_stiffness * p.knee_overlap;
  return 0.5 * (normalSpringForce(delta, p) + knee_force) * (delta - p.knee_overlap) +
         0.5 * knee_force * p.knee_overlap;
}

struct LinearDashpotNormal {
  static constexpr const char* name = "linear-dashpot";
  static constexpr const char* description =
      "F_n = K delta + 2 alpha sqrt(K M_eq) d(delta)/dt, repulsive only (Iliescu et al. 2010)";

  // The dashpot 2 alpha sqrt(K M_eq), N s/m: a pair list keeps it per pair.
  static double dashpot(double reduced_mass, const ContactParams& p) {
    return 2.0 * p.damping_ratio * std::sqrt(p.normal_stiffness * reduced_mass);
  }
  static NormalResult evaluate(const NormalContact& c, const ContactParams& p) {
    const double elastic = normalSpringForce(c.overlap, p);
    const double total = std::max(0.0, elastic + c.dashpot * c.overlap_rate);
    // The damping part is what the total adds to the spring, also when clipped at zero.
    return {total, (total - elastic) * c.overlap_rate};
  }
  static double energy(double overlap, double /*curvature*/, const ContactParams& p) {
    return normalSpringEnergy(overlap, p);
  }
  // The largest dF/d(delta) up to any overlap: the branch beyond the knee (never the softer:
  // World::deriveCrackContacts).
  static double stiffestTangent(const ContactParams& p, double /*overlap_times_curvature*/) {
    return p.normal_stiffness;
  }
};

}  // namespace chipdem
