#pragma once
// Hertz's normal law in the plane: the force grows as the overlap to the power 3/2.
//
// Two parallel cylinders (discs of thickness t) have no Hertz law of their own: their
// approach depends logarithmically on how far away it is measured, so a 2-D overlap has no
// unique force. This law keeps what granular codes mean by Hertz, the sphere's power law, per
// unit thickness so that the thickness cancels as for every other force:
//   F_e = (4/3) K sqrt(delta / R*) delta,   K = E* t (contacts.normal_modulus_GPa x thickness),
// 1/R* = 1/r_i + 1/r_j (a disc on the tool's flat face: R* = r). It is the 3-D Hertz force of
// two spheres of reduced radius R* scaled by t / R*. Its tangent stiffness is
//   k(delta) = dF_e/d(delta) = 2 K sqrt(delta / R*)   (K at delta = R*/4),
// and its energy (8/15) K sqrt(delta / R*) delta^2. The dashpot is a damping ratio alpha of the
// tangent stiffness, F_d = 2 alpha sqrt(k(delta) M_eq) d(delta)/dt (Tsuji's form): delta^(1/4)
// times a constant, so the coefficient of restitution depends on alpha alone, not on the
// impact speed. Repulsive only, as the linear law.
#include <algorithm>
#include <cmath>

#include "engine/laws/contact_params.h"

namespace chipdem {

struct HertzNormal {
  static constexpr const char* name = "hertz";
  static constexpr const char* description =
      "F_n = (4/3) K sqrt(delta/R*) delta + 2 alpha sqrt(k(delta) M_eq) d(delta)/dt, "
      "k = 2 K sqrt(delta/R*), repulsive only (Hertz's power 3/2 per unit thickness)";

  // The overlap-free part of the dashpot, 2 alpha sqrt(2 K M_eq), N s/m; the contact
  // multiplies it by (delta / R*)^(1/4).
  static double dashpot(double reduced_mass, const ContactParams& p) {
    return 2.0 * p.damping_ratio * std::sqrt(2.0 * p.normal_stiffness * reduced_mass);
  }
  static NormalResult evaluate(const NormalContact& c, const ContactParams& p) {
    const double root = std::sqrt(c.overlap * c.curvature);  // sqrt(delta / R*)
    const double elastic = (4.0 / 3.0) * p.normal_stiffness * root * c.overlap;
    const double total = std::max(0.0, elastic + c.dashpot * std::sqrt(root) * c.overlap_rate);
    return {total, (total - elastic) * c.overlap_rate};
  }
  static double energy(double overlap, double curvature, const ContactParams& p) {
    return (8.0 / 15.0) * p.normal_stiffness * std::sqrt(overlap * curvature) * overlap * overlap;
  }
  // The largest dF/d(delta) up to the overlap where delta / R* reaches the bound.
  static double stiffestTangent(const ContactParams& p, double overlap_times_curvature) {
    return 2.0 * p.normal_stiffness * std::sqrt(overlap_times_curvature);
  }
};

}  // namespace chipdem
