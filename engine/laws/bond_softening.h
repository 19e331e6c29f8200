#pragma once
// Failure and softening of a cohesive beam (a crack band). The failure index f is the larger
// ratio of an undamaged stress to its strength: max normal (axial + bending) over the tensile
// strength, or peak shear over the shear strength. Crushing (the most compressive normal stress
// reaching the compressive strength) ruptures the bond at once: axial compression is never
// damaged (a crack closes), so it cannot soften, and the faces then touch as a crack contact.
// The bond is intact while the largest index reached so far, kappa, is below 1; past
// it the stress falls linearly with kappa to zero at kappa_f, where the bond ruptures:
//   stress = strength (kappa_f - kappa) / (kappa_f - 1),  D = 1 - (kappa_f - kappa) / ((kappa_f - 1) kappa).
// In uniaxial tension the area under that curve times the bond volume A L0 is G_c A, so
//   kappa_f = 2 G_c E / (sigma_T^2 L0) = softeningLength / L0;
// kappa_f <= 1 (G_c below the elastic energy at the strength) is a brittle bond that ruptures
// at the strength. The same kappa_f holds in every mode: the energy is exact in mode I only.
#include <algorithm>

#include "engine/laws/beam_bond.h"
#include "engine/model/bond_arrays.h"

namespace chipdem {

struct FailureIndex {
  double value;        // tension or shear: softens past 1, ruptures at kappa_f
  FailureMode mode;    // which of the two
  double compression;  // crushing: ruptures at 1 (0 without a compressive strength)
};

// A bond type's strengths as reciprocals, derived once per type: the index is a product, not a
// division, in the bond loop. The ratios are those of the formulas above to within an ulp.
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

// Crushing: the most compressive normal stress over the compressive strength (0 without one).
inline double compressionIndex(const BeamBondResult& r, const StrengthReciprocals& s) {
  return s.compressive > 0 ? -r.effective_min_normal_stress * s.compressive : 0.0;
}

inline FailureIndex failureIndex(const BeamBondResult& r, const StrengthReciprocals& s) {
  FailureIndex f{r.effective_max_normal_stress * s.tensile, FailureMode::Tensile, compressionIndex(r, s)};
  const double shear = r.effective_shear_stress * s.shear;
  if (shear > f.value) f.value = shear, f.mode = FailureMode::Shear;
  return f;
}
inline FailureIndex failureIndex(const BeamBondResult& r, const BeamSection& s) {
  return failureIndex(r, StrengthReciprocals(s));
}

// The mode a bond ruptures in this evaluation, or Intact.
inline FailureMode ruptureMode(const FailureIndex& f, double kappa_f) {
  if (f.value >= kappa_f) return f.mode;
  if (f.compression >= 1) return FailureMode::Compressive;
  return FailureMode::Intact;
}

// kappa_f of one bond: never below 1; 1 (brittle) for the stress-based rules, which do not
// soften (the scene validator refuses a fracture energy with them). The first form takes
// effectiveSofteningLength(section).
inline double ruptureIndex(double softening_length, double rest_length) {
  return std::max(1.0, softening_length / rest_length);
}
inline double effectiveSofteningLength(const BeamSection& s) {
  return s.failure_rule == FailureRule::BondStress ? s.softeningLength() : 0.0;
}
inline double ruptureIndex(const BeamSection& s, double rest_length) {
  return ruptureIndex(effectiveSofteningLength(s), rest_length);
}

// D(kappa) for kappa < kappa_f; 0 while kappa <= 1.
inline double softeningDamage(double kappa, double kappa_f) {
  if (kappa <= 1) return 0;
  return 1 - (kappa_f - kappa) / ((kappa_f - 1) * kappa);
}

}  // namespace chipdem
