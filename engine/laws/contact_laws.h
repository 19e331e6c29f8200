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
  // Below this overlap the normal spring is soft_normal_stiffness, beyond it normal_stiffness
  // (crack faces: as stiff as the broken bond up to the overlap where it fails in compression,
  // so breaking a compressed bond hands its force and energy on unchanged). 0: linear.
  double knee_overlap = 0;          // m
  double soft_normal_stiffness = 0;  // N/m
};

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

// The seed paper's law: F_n = K delta + 2 alpha sqrt(K M_eq) d(delta)/dt, repulsive only
// (the spring bilinear where ContactParams has a knee).
struct LinearDashpotNormal {
  static constexpr const char* name = "linear-dashpot";
  static NormalResult evaluate(const NormalInput& in, const ContactParams& p) {
    return evaluate(in.overlap, in.overlap_rate, dashpot(in.reduced_mass, p), p);
  }
  // The dashpot 2 alpha sqrt(K M_eq), N s/m: a pair list keeps it per pair.
  static double dashpot(double reduced_mass, const ContactParams& p) {
    return 2.0 * p.damping_ratio * std::sqrt(p.normal_stiffness * reduced_mass);
  }
  static NormalResult evaluate(double overlap, double overlap_rate, double dashpot,
                               const ContactParams& p) {
    const double elastic = normalSpringForce(overlap, p);
    const double total = std::max(0.0, elastic + dashpot * overlap_rate);
    // The damping part is what the total adds to the spring, also when clipped at zero.
    return {total, normalSpringEnergy(overlap, p), (total - elastic) * overlap_rate};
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
