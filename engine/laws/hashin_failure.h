#pragma once
// Failure of a bond on the continuum stress around it (FailureRule::HashinMatrix): Hashin's
// matrix mode on the mean stress of the bond's two discs in the fibre frame,
//   f = sqrt( (max(sigma_22, 0) / Y_T)^2 + (tau_12 / S_12)^2 ),
// softening past f = 1 with the mixed-mode energy of its two terms (bond_softening.h).
// Transverse compression does not fail the matrix here; crushing stays the bond's own axial
// compression (bond_softening.h), as in every rule. Why: with bonds
// failing on their own stress the lattice ties S12 / Y_T to about 0.58 whatever the bond
// strengths (docs/calibration.md); on the disc stress the two strengths are set independently.
#include <algorithm>
#include <cmath>

#include "engine/laws/bond_softening.h"
#include "engine/model/vec2.h"

namespace chipdem {

// The virial tensor of a disc, S_ab = (1/V) sum r_a f_b: a the normal of the plane the force
// crosses, b the force's direction. Not symmetrised: the disc's couples balance its
// antisymmetric part, and the matrix mode needs the traction on one plane (below).
struct PlaneStress {
  double xx = 0, yy = 0, xy = 0, yx = 0;  // Pa, tension positive
};

// The traction on the fibre-parallel plane (normal e2 = e1 turned by +90 deg; Puck's action
// plane of the matrix mode): sigma_22 = e2.S.e2 across it, tau_12 = e2.S.e1 along the fibres.
// The fibre bonds (branch along e1) add nothing to it: the matrix mode reads what crosses the
// matrix, not the fibres' bending.
struct FibreFrameStress {
  double transverse, shear;  // Pa: sigma_22, tau_12
};
inline FibreFrameStress inFibreFrame(const PlaneStress& s, Vec2 fibre) {
  const double c = fibre.x(), n = fibre.y();  // e1 = (c, n), e2 = (-n, c)
  return {n * n * s.xx - n * c * (s.xy + s.yx) + c * c * s.yy,
          -n * c * s.xx - n * n * s.xy + c * c * s.yx + n * c * s.yy};
}

// The two terms of the criterion: the opening traction and the shear traction, each over its
// strength (compression across the fibres does not count).
struct HashinTerms {
  double transverse, shear;
  double index() const { return std::sqrt(transverse * transverse + shear * shear); }
};
inline HashinTerms hashinTerms(const FibreFrameStress& s, const StrengthReciprocals& r) {
  return {std::max(s.transverse, 0.0) * r.transverse, std::abs(s.shear) * r.in_plane_shear};
}

inline double hashinMatrixIndex(const FibreFrameStress& s, double transverse_strength,
                                double in_plane_shear_strength) {
  StrengthReciprocals r;
  r.transverse = 1 / transverse_strength;
  r.in_plane_shear = 1 / in_plane_shear_strength;
  return hashinTerms(s, r).index();
}

// The failure index of a HashinMatrix bond: the mode is the larger of the two terms; crushing
// from the bond's undamaged axial stress, Pa.
inline FailureIndex hashinFailureIndex(const FibreFrameStress& local, double axial,
                                       const StrengthReciprocals& s) {
  const HashinTerms t = hashinTerms(local, s);
  return {t.index(), t.transverse >= t.shear ? FailureMode::Tensile : FailureMode::Shear,
          compressionIndex(axial, s), modeIIShare(t.transverse, t.shear)};
}

}  // namespace chipdem
