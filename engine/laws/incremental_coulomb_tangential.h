#pragma once
// The tangential law: an incremental spring with history and a Coulomb limit,
// xi += v_t dt; F_t = -K_t xi, |F_t| <= mu F_n.
#include <cmath>

#include "engine/laws/contact_params.h"

namespace chipdem {

struct IncrementalCoulombTangential {
  static constexpr const char* name = "incremental-coulomb";
  static constexpr const char* description =
      "incremental spring K_t with history per contact, Coulomb limit mu F_n";

  static TangentialResult evaluate(double spring, const TangentialInput& in,
                                   const ContactParams& p) {
    const double trial = spring + in.slip_rate * in.dt;
    const double limit = p.friction_coefficient * in.normal_force;
    double force = -p.tangential_stiffness * trial;
    double next = trial;
    double work = 0;
    if (std::abs(force) > limit) {
      force = std::copysign(limit, force);
      next = -force / p.tangential_stiffness;
      work = limit * std::abs(trial - next);
    }
    return {force, next, springEnergy(next, p), work};
  }
  // J, what a spring of extension xi stores (and friction takes when the contact opens).
  static double springEnergy(double spring, const ContactParams& p) {
    return 0.5 * p.tangential_stiffness * spring * spring;
  }
  static double stiffness(const ContactParams& p) { return p.tangential_stiffness; }
};

}  // namespace chipdem
