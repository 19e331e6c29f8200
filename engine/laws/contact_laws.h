#pragma once
// Contact law composed of a normal, a tangential and a cohesive part (MercuryDPM style).
// Each part is a small value type; the composed law is instantiated once per combination so
// the pair loop is inlined (no virtual call per contact).
#include <algorithm>
#include <cmath>

namespace chipdem {

struct ContactParams {
  double normal_stiffness = 0;      // K, N/m
  double tangential_stiffness = 0;  // K_t, N/m
  double damping_ratio = 0;         // alpha
  double friction_coefficient = 0;  // mu
};

struct NormalInput {
  double overlap;       // delta > 0 when interpenetrating, m
  double overlap_rate;  // d(delta)/dt, > 0 while approaching, m/s
  double reduced_mass;  // M_eq, kg
};
struct NormalResult {
  double force;            // >= 0, repulsive along the normal
  double energy;           // J, elastic
  double damping_power;    // W, >= 0
};

// The seed paper's law: F_n = K delta + 2 alpha sqrt(K M_eq) d(delta)/dt, repulsive only.
struct LinearDashpotNormal {
  static constexpr const char* name = "linear-dashpot";
  static NormalResult evaluate(const NormalInput& in, const ContactParams& p) {
    const double elastic = p.normal_stiffness * in.overlap;
    const double c = 2.0 * p.damping_ratio * std::sqrt(p.normal_stiffness * in.reduced_mass);
    const double total = std::max(0.0, elastic + c * in.overlap_rate);
    // The damping part is what the total adds to the spring, also when clipped at zero.
    return {total, 0.5 * elastic * in.overlap, (total - elastic) * in.overlap_rate};
  }
};

struct TangentialInput {
  double slip_rate;     // tangential relative velocity of the contact points, m/s
  double normal_force;  // N
  double dt;            // s
};
struct TangentialResult {
  double force;              // along +t (opposes the spring's extension)
  double spring;             // new history value, m
  double energy;             // J, stored in the spring
  double friction_work;      // J dissipated by sliding in this step, >= 0
};

// Incremental spring with a Coulomb limit: xi += v_t dt; F_t = -K_t xi, |F_t| <= mu F_n.
struct IncrementalCoulombTangential {
  static constexpr const char* name = "incremental-coulomb";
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
    return {force, next, 0.5 * p.tangential_stiffness * next * next, work};
  }
};

// No cohesion between unbonded particles.
struct NoCohesion {
  static constexpr const char* name = "none";
  static double force(double /*overlap*/) { return 0.0; }
};

template <class Normal, class Tangential, class Cohesive>
struct ComposedContactLaw {
  using NormalPart = Normal;
  using TangentialPart = Tangential;
  using CohesivePart = Cohesive;
};

}  // namespace chipdem
