#pragma once
// Continuum stress of a disc from the forces on it (the virial, after Andre et al. 2013):
//   S_i = (1/V_i) sum_c r_ic (x) f_ic,   (S_i)_ab = (1/V_i) sum_c (r_ic)_a (f_ic)_b,
// r_ic: from the disc's centre to the point where interaction c acts (a bond's midpoint, a
// contact's mid-overlap point, the tool's contact point), f_ic: the force on the disc there.
// Sign: tension positive (two discs pulled apart by a bond give sigma_nn > 0). External loads
// act at the centre (r = 0) and add nothing; the bonds' end couples are not forces and add
// nothing either (they balance S's antisymmetric part; its symmetric part is the Cauchy stress
// of an interior disc in equilibrium). The failure rule reads the traction on the
// fibre-parallel plane from it (hashin_failure.h).
// V_i = 2 sqrt(3) r^2 t, the disc's cell in the triangular lattice (its Voronoi hexagon, the
// area per disc d x d sqrt(3)/2): with the disc's own area pi r^2 t an interior disc of the
// dense lattice would read 10 % high (the packing fraction 0.907). Free-surface discs read low
// (they have no neighbours on one side): the stress is that of a full cell.
#include <cmath>
#include <cstdint>

#include "engine/laws/hashin_failure.h"
#include "engine/world/world.h"

namespace chipdem {

// Whether some bond type fails on the disc stress: otherwise it is never computed.
bool discStressNeeded(const World& w);

// Inline: the gather takes it for every disc of every step.
inline double discCellVolume(double radius, double thickness) {
  return 2 * std::sqrt(3.0) * radius * radius * thickness;
}

// The stress of disc q with its bonds evaluated at the current state, this step's
// touchable-pair outputs and (tool_candidate >= 0: its index among the tool's candidates) the
// tool's force, at the current positions: the full tensor, for tests and diagnostics. The step
// itself keeps only the fibre-plane traction, summed in the bond phase and the gather
// (fibrePlaneTerm); its bonds saw the half-step velocities, so the two agree where the bonds'
// damping is idle (at rest, or without damping).
PlaneStress discStress(const World& w, std::int32_t q, long tool_candidate);

// One force f acting at r from a disc's centre: its term of the fibre-plane traction times the
// disc's volume, (e2.r)(e2.f) and (e2.r)(e1.f) (the part of r (x) f that inFibreFrame keeps).
inline FibreFrameStress fibrePlaneTerm(Vec2 r, Vec2 f, Vec2 fibre) {
  const double c = fibre.x(), n = fibre.y();  // e1 = (c, n), e2 = (-n, c)
  const double r2 = c * r.y() - n * r.x();
  return {r2 * (c * f.y() - n * f.x()), r2 * (c * f.x() + n * f.y())};
}
inline void addFibrePlaneTerm(FibreFrameStress& sum, Vec2 r, Vec2 f, Vec2 fibre) {
  const FibreFrameStress t = fibrePlaneTerm(r, f, fibre);
  sum.transverse += t.transverse;
  sum.shear += t.shear;
}

// The traction a stress-based rule reads for the bond (i, j): the mean of its free discs'
// tractions on the fibre-parallel plane (the mean of the stresses, rotated: the rotation is
// linear). A clamped disc's virial lacks the clamp's reaction, so it is not the material's
// stress; a bond between two clamped discs reads zero (both ends prescribed: its failure would
// change nothing).
inline FibreFrameStress bondFibrePlaneStress(const ParticleArrays& p, std::int32_t i, std::int32_t j) {
  if (!(p.clamped[i] | p.clamped[j]))  // the common case: (1 a + 1 b) / 2, the same bits
    return {(p.fibre_plane_normal_stress[i] + p.fibre_plane_normal_stress[j]) * 0.5,
            (p.fibre_plane_shear_stress[i] + p.fibre_plane_shear_stress[j]) * 0.5};
  const double wi = p.clamped[i] ? 0.0 : 1.0, wj = p.clamped[j] ? 0.0 : 1.0;
  if (wi + wj == 0) return {0, 0};
  const double inv = wi + wj == 2 ? 0.5 : 1.0;  // 1 / (wi + wj) without the divider
  auto mean = [&](const auto& v) { return (wi * v[i] + wj * v[j]) * inv; };
  return {mean(p.fibre_plane_normal_stress), mean(p.fibre_plane_shear_stress)};
}

}  // namespace chipdem
