#pragma once
// 2-D Euler-Bernoulli cohesive beam between two particle centres (after Andre et al. 2012).
// Kinematics: stretch dL = L - L0; bond rotation phi from the rest direction; end rotations
// psi_k = theta_k - phi. Elastic energy
//   U = 1/2 (EA/L0) dL^2 + (EI/L0) (2 psi_i^2 + 2 psi_i psi_j + 2 psi_j^2),
// and every force and torque below is minus its gradient, so the law conserves energy and
// angular momentum exactly. Damping is Kelvin-Voigt: each generalised strain s is replaced by
// s + tau ds/dt in the forces only (energy and stress use the elastic part).
// Damage D (see bond_softening.h) scales the bending and the tensile axial stiffness by 1 - D;
// the crushing damage D_c scales the compressive axial stiffness by 1 - D_c, so a bond cracked
// in tension still closes like an intact one.
#include <cmath>

#include "engine/model/bond_arrays.h"
#include "engine/model/vec2.h"

namespace chipdem {

struct BeamBondInput {
  Vec2 rel_position;   // x_j - x_i
  Vec2 rel_velocity;   // v_j - v_i
  double theta_i, theta_j, omega_i, omega_j;
  Vec2 rest_dir;       // unit, i -> j at rest
  double rest_length;
};

struct BeamBondResult {
  Vec2 force_on_j;        // i receives -force_on_j
  double torque_i, torque_j;
  double max_normal_stress;  // Pa: axial + bending, tension positive
  double min_normal_stress;  // Pa: axial - bending (most compressive fibre of the section)
  double axial_stress;       // Pa: the section's mean, tension positive
  double shear_stress;       // Pa: peak of the rectangular section, 3V/(2A)
  double energy;             // J, elastic, of the damaged bond
  double dissipation_power;  // W, >= 0
  // Of the undamaged bond, for the failure index: the stresses above are the damaged ones.
  double effective_max_normal_stress, effective_min_normal_stress, effective_shear_stress;
  double effective_axial_stress;
  double damageable_energy;  // J: the part of the undamaged energy that D scales
  double crushable_energy;   // J: the part that D_c scales (the axial energy in compression)
};

// x wrapped to [-pi, pi]; glibc's std::remainder is slow enough to dominate the bond loop.
// Below 3 in magnitude nearbyint(x / 2 pi) is +-0 and the general form returns x (+0 for -0,
// as x + 0.0 does): the branch skips a division and a libm call for every intact bond.
inline double wrapAngle(double x) {
  constexpr double kTwoPi = 2 * M_PI;
  if (std::abs(x) < 3.0) return x + 0.0;
  return x - kTwoPi * std::nearbyint(x / kTwoPi);
}

// atan(u) for |u| <= 1/8: the odd series to u^17, whose truncation is below 3e-18 relative.
inline double atanSeries(double u) {
  const double u2 = u * u;
  const double series =
      -1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 + u2 * (-1.0 / 11 + u2 * (1.0 / 13 +
      u2 * (-1.0 / 15 + u2 * (1.0 / 17)))))));
  return u + u * (u2 * series);
}

// atan(k / 8), k = 0 .. 8, as the nearest double and the rest (their sum to ~1e-33).
inline constexpr double kAtanEighthHi[9] = {
    0, 0.12435499454676144, 0.24497866312686414, 0.35877067027057225, 0.4636476090008061,
    0.5585993153435624, 0.6435011087932844, 0.7188299996216245, 0.7853981633974483};
inline constexpr double kAtanEighthLo[9] = {
    0, -3.1253241424539383e-18, 1.0698755618734451e-17, -2.4623815582638635e-17,
    2.2698777452961687e-17, -5.4556305485916264e-18, 1.5834785051444286e-17,
    -2.1478388444456983e-17, 3.061616997868383e-17};

// The centre of atan's reduction for a = |t| <= 1, as k of k / 8: 0 up to 1/8 (the series on t
// itself), else the nearest eighth (a tie to the even one), so |a - k/8| <= 1/16 and, as
// k/8 / 2 <= a <= 2 k/8, a - k/8 is exact. Rounds by adding 2^52 (no floor: SSE2 has none).
inline double atanEighth(double a) { return a <= 0.125 ? 0.0 : (8 * a + 0x1p52) - 0x1p52; }

// atan(t) for |t| <= 1 from the centre k (atanEighth) and atan(k/8) as hi + lo:
// atan(k/8) + atan(u), u = (|t| - k/8) / (1 + |t| k/8), |u| <= 1/16 (beam_block.cpp selects the
// table's entries, so the block and bondRotationAngle share this, bit for bit). At k = 0 it is
// the series on t (u = |t| exactly, and 0 + (0 + s) = s).
inline double reducedAtan(double t, double k, double atan_hi, double atan_lo) {
  const double a = std::abs(t), c = 0.125 * k;
  const double u = (a - c) / (1 + a * c);
  return std::copysign(atan_hi + (atan_lo + atanSeries(u)), t);  // copysign: atan2(-0, x) is -0
}

// atan2(y, x) for a bond's rotation from its rest direction. Intact bonds seldom turn by more
// than 45 degrees, so within |y| <= x the reduction and series replace the libm call (the block
// vectorises them): the result is within 2 ulp of std::atan2 (test BondRotationAngle). Larger
// angles and NaN take std::atan2.
inline double bondRotationAngle(double y, double x) {
  if (!(std::abs(y) <= x)) return std::atan2(y, x);
  const double t = y / x, k = atanEighth(std::abs(t));
  const int entry = k >= 0 && k <= 8 ? static_cast<int>(k) : 0;  // NaN (y = x = 0): entry 0, NaN out
  return reducedAtan(t, k, kAtanEighthHi[entry], kAtanEighthLo[entry]);
}

// What the law needs of a section, derived once per bond type rather than per bond and step:
// the products, and the reciprocals that turn the law's divisions by the section into
// multiplications.
struct BeamSectionConstants {
  double area, second_moment, axial_rigidity, bending_rigidity, half_width;  // m^2, m^4, N, N m^2, m
  double inv_area;                // 1/m^2
  double bending_stress_factor;   // half_width / second_moment, 1/m^3: stress per moment
  double shear_stress_factor;     // 3 / (2 area), 1/m^2: peak shear stress per shear force
  BeamSectionConstants() = default;
  explicit BeamSectionConstants(const BeamSection& s)
      : area(s.area()),
        second_moment(s.secondMoment()),
        axial_rigidity(s.youngs_modulus * s.area()),
        bending_rigidity(s.youngs_modulus * s.secondMoment()),
        half_width(0.5 * s.width),
        inv_area(1 / s.area()),
        bending_stress_factor(0.5 * s.width / s.secondMoment()),
        shear_stress_factor(1.5 / s.area()) {}
};

// Damage of one bond: D (opening and sliding) and D_c (crushing).
struct BondDamage {
  double opening = 0, crushing = 0;
};

namespace beam_detail {

// The law at damage D; the bond loop evaluates undamaged bonds a block at a time with the same
// expressions (beam_block.h).
inline BeamBondResult evaluate(const BeamBondInput& in, const BeamSectionConstants& s,
                               double damping_time, BondDamage damage) {
  // Reciprocals once, then products.
  const double L = in.rel_position.norm(), inv_L = 1 / L, inv_L0 = 1 / in.rest_length;
  const Vec2 e = in.rel_position * inv_L;
  const Vec2 e_perp = perp(e);
  const double phi = bondRotationAngle(cross(in.rest_dir, e), in.rest_dir.dot(e));
  const double phi_rate = in.rel_velocity.dot(e_perp) * inv_L;
  const double stretch = L - in.rest_length;
  const double stretch_rate = in.rel_velocity.dot(e);
  // Wrapped so a fragment spinning as a rigid body does not see a 2 pi jump at phi = +-pi.
  const double psi_i = wrapAngle(in.theta_i - phi);
  const double psi_j = wrapAngle(in.theta_j - phi);
  const double psi_i_rate = in.omega_i - phi_rate, psi_j_rate = in.omega_j - phi_rate;

  const double k_axial = s.axial_rigidity * inv_L0;
  const double k_bend = s.bending_rigidity * inv_L0;
  const double tau = damping_time;

  const double intact = 1 - damage.opening;
  const double axial_factor = stretch > 0 ? intact : 1 - damage.crushing;
  const double axial_elastic = k_axial * stretch;
  const double moment_i_elastic = k_bend * (4 * psi_i + 2 * psi_j);
  const double moment_j_elastic = k_bend * (2 * psi_i + 4 * psi_j);
  const double axial = axial_factor * (axial_elastic + tau * k_axial * stretch_rate);
  const double moment_i =
      intact * (moment_i_elastic + tau * k_bend * (4 * psi_i_rate + 2 * psi_j_rate));
  const double moment_j =
      intact * (moment_j_elastic + tau * k_bend * (2 * psi_i_rate + 4 * psi_j_rate));

  BeamBondResult r;
  r.force_on_j = -axial * e + ((moment_i + moment_j) * inv_L) * e_perp;
  r.torque_i = -moment_i;
  r.torque_j = -moment_j;
  const double bending_stress =
      std::max(std::abs(moment_i_elastic), std::abs(moment_j_elastic)) * s.bending_stress_factor;
  const double axial_stress = axial_elastic * s.inv_area;
  r.effective_axial_stress = axial_stress;
  r.axial_stress = axial_factor * axial_stress;
  r.effective_max_normal_stress = axial_stress + bending_stress;
  r.effective_min_normal_stress = axial_stress - bending_stress;
  r.max_normal_stress = axial_factor * axial_stress + intact * bending_stress;
  r.min_normal_stress = axial_factor * axial_stress - intact * bending_stress;
  const double shear_force = (moment_i_elastic + moment_j_elastic) * inv_L0;
  r.effective_shear_stress = std::abs(shear_force) * s.shear_stress_factor;
  r.shear_stress = intact * r.effective_shear_stress;
  const double axial_energy = 0.5 * k_axial * stretch * stretch;
  const double bending_energy = 2 * k_bend * (psi_i * psi_i + psi_i * psi_j + psi_j * psi_j);
  r.damageable_energy = (stretch > 0 ? axial_energy : 0.0) + bending_energy;
  r.crushable_energy = stretch > 0 ? 0.0 : axial_energy;
  r.energy = axial_factor * axial_energy + intact * bending_energy;
  r.dissipation_power =
      tau * (axial_factor * k_axial * stretch_rate * stretch_rate +
             intact * 4 * k_bend *
                 (psi_i_rate * psi_i_rate + psi_i_rate * psi_j_rate + psi_j_rate * psi_j_rate));
  return r;
}

}  // namespace beam_detail

inline BeamBondResult evaluateBeamBond(const BeamBondInput& in, const BeamSectionConstants& c,
                                       double damping_time, BondDamage damage = {}) {
  return beam_detail::evaluate(in, c, damping_time, damage);
}
inline BeamBondResult evaluateBeamBond(const BeamBondInput& in, const BeamSection& s,
                                       double damping_time, BondDamage damage = {}) {
  return evaluateBeamBond(in, BeamSectionConstants(s), damping_time, damage);
}

}  // namespace chipdem
