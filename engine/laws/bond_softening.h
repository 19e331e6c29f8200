#pragma once
// Failure and softening of a cohesive beam: two damage variables, each grown by its own index
// with linear softening whose area is a fracture energy times the bond's section.
//  - Opening and sliding: the index lambda of the type's rule (bond-stress: the larger of the
//    tension-side normal stress over the tensile strength, a, and the peak shear over the shear
//    strength, b; hashin-matrix: sqrt(a^2 + b^2) of its discs' traction). Its mode-II share is
//    beta = b^2 / (a^2 + b^2), and its energy Benzeggagh-Kenane's
//      G_c(beta) = G_Ic + (G_IIc - G_Ic) beta^eta.
//    The damage D scales the bending and the tensile axial stiffness (a crack closes: axial
//    compression is not scaled by D).
//  - Crushing: the index of the section's true compression, -sigma_axial / sigma_C (bending
//    is not crushing: its compressed side is balanced by a tension side, which fails first
//    through the rule above). Its damage D_c scales the compressive axial stiffness, with the
//    crushing fracture energy.
// The law of each: while lambda <= 1 (the largest reached so far) D = 0; past it the
// stress falls linearly with lambda to zero at lambda_f, where the bond ruptures:
//   D(lambda) = c (1 - 1/lambda),  c = lambda_f / (lambda_f - 1).
// The stored energy that D scales is U0 = U1 lambda^2 on a proportional path, so the energy
// dissipated to rupture is U1 lambda_f; setting it to G A gives lambda_f = G A lambda^2 / U0,
// from the current state, whatever the mode or the path's mix of axial and bending. D never
// falls (unloading follows the damaged secant), and each increment dissipates exactly the
// energy under the softening line between the two states, U0 / lambda^2 c (lambda - lambda(D_old)):
// on a proportional path the increments sum to G A to rounding. lambda_f <= 1 (G A below the
// elastic energy at the strength) is a brittle bond: it ruptures at the strength and releases
// what it stored.
#include <algorithm>
#include <cmath>

#include "engine/laws/beam_bond.h"
#include "engine/model/bond_arrays.h"

namespace chipdem {

struct FailureIndex {
  double value;          // lambda of opening and sliding
  FailureMode mode;      // Tensile or Shear: the larger of the two terms
  double compression;    // crushing index (0 without a compressive strength)
  double mode_II_share;  // beta = b^2 / (a^2 + b^2) in [0, 1]; 0 when both are 0
};

// A bond type's strengths as reciprocals, derived once per type: the index is a product, not a
// division, in the bond loop.
struct StrengthReciprocals {
  double tensile = 0, shear = 0;            // 1/Pa: BondStress
  double transverse = 0, in_plane_shear = 0;  // 1/Pa: HashinMatrix
  double compressive = 0;                    // 1/Pa; 0: no crushing
  StrengthReciprocals() = default;
  explicit StrengthReciprocals(const BeamSection& s)
      : tensile(1 / s.tensile_strength),
        shear(1 / s.shear_strength),
        transverse(1 / s.transverse_strength),
        in_plane_shear(1 / s.in_plane_shear_strength),
        compressive(s.compressive_strength > 0 ? 1 / s.compressive_strength : 0.0) {}
};

// Crushing: the section's mean compressive stress over the compressive strength (+-0 without
// one: the reciprocal is 0, and the index never reaches 1).
inline double compressionIndex(double effective_axial_stress, const StrengthReciprocals& s) {
  return -effective_axial_stress * s.compressive;
}

inline double modeIIShare(double normal_term, double shear_term) {
  const double n2 = normal_term * normal_term, s2 = shear_term * shear_term;
  return n2 + s2 > 0 ? s2 / (n2 + s2) : 0.0;
}

// BondStress, from the undamaged bond's stresses (BeamBondResult's effective_*), Pa.
inline FailureIndex failureIndex(double max_normal, double axial, double shear_stress,
                                 const StrengthReciprocals& s) {
  const double normal = std::max(max_normal, 0.0) * s.tensile, shear = shear_stress * s.shear;
  FailureIndex f{normal, FailureMode::Tensile, compressionIndex(axial, s), modeIIShare(normal, shear)};
  if (shear > f.value) f.value = shear, f.mode = FailureMode::Shear;
  return f;
}
inline FailureIndex failureIndex(const BeamBondResult& r, const StrengthReciprocals& s) {
  return failureIndex(r.effective_max_normal_stress, r.effective_axial_stress, r.effective_shear_stress, s);
}
inline FailureIndex failureIndex(const BeamBondResult& r, const BeamSection& s) {
  return failureIndex(r, StrengthReciprocals(s));
}

// G_c(beta), J/m^2 (Benzeggagh-Kenane).
inline double mixedModeToughness(const BeamSection& s, double mode_II_share) {
  const double beta = std::clamp(mode_II_share, 0.0, 1.0);
  const double weight = beta == 0 ? 0.0 : std::pow(beta, s.mixed_mode_exponent);
  return s.fracture_energy_mode_I + (s.fracture_energy_mode_II - s.fracture_energy_mode_I) * weight;
}

// Whether the damage softens (lambda_f > 1) rather than rupturing brittle at the strength: G A
// above the undamaged energy U0 / lambda^2 at the strength.
inline bool softens(double index, double undamaged_energy, double toughness_area) {
  return undamaged_energy > 0 && toughness_area * index * index > undamaged_energy;
}

// One damage variable's growth in an evaluation.
struct DamageGrowth {
  double damage = 0;       // after, in [0, 1]; 1: ruptured
  double softening = 0;    // J, the energy under the softening line between the two states
  // J, what the stored energy lost beyond that: the step's discreteness (the damage grew at the
  // end state) and, at rupture, what was left; all of it for a brittle bond.
  double released = 0;
  bool ruptured = false;
};

// The damage the index calls for at the current state: index lambda, U0 the undamaged energy
// that the damage scales, J, and G A, J (G times the section). >= 1: rupture. With U0 = 0
// (nothing stored in that part) lambda_f is unbounded and D = 1 - 1/lambda (the stress stays at
// the strength).
inline double softeningDamage(double index, double undamaged_energy, double toughness_area) {
  if (index <= 1) return 0;
  const double g = toughness_area * index;
  const double denominator = g * index - undamaged_energy;  // U0 (lambda_f - 1)
  if (denominator <= 0) return 1;                           // lambda_f <= 1: brittle
  return std::min(1.0, (index - 1) * g / denominator);
}

// D grows from damage_before to what the index calls for (never falls). The energy under the
// softening line from the index at which damage_before is reached on this path,
// lambda(D) = 1 / (1 - D / c), to the current one (to lambda_f at rupture) is U1 c (lambda - lambda(D)),
// U1 = U0 / lambda^2.
inline DamageGrowth growDamage(double index, double undamaged_energy, double toughness_area,
                               double damage_before) {
  DamageGrowth g;
  g.damage = damage_before;
  const double trial = softeningDamage(index, undamaged_energy, toughness_area);
  if (trial <= damage_before) return g;
  g.ruptured = trial >= 1;
  g.damage = g.ruptured ? 1.0 : trial;
  const double stored_loss = (g.damage - damage_before) * undamaged_energy;
  const double u1 = undamaged_energy / (index * index);
  if (u1 > 0 && toughness_area > u1) {  // lambda_f > 1
    const double lambda_f = toughness_area / u1;
    const double c = lambda_f / (lambda_f - 1);
    const double from = damage_before > 0 ? 1 / (1 - damage_before / c) : 1.0;
    const double to = g.ruptured ? lambda_f : index;
    g.softening = std::clamp(u1 * c * (to - from), 0.0, stored_loss);
  }
  g.released = stored_loss - g.softening;
  return g;
}

}  // namespace chipdem
