#pragma once
// The beam law (beam_bond.h) of undamaged bonds evaluated a block at a time, one array per
// quantity. Why: a bond's evaluation is one long chain of dependent operations, and inside the
// bond loop (gathers, failure rules, scatters) one bond fills the core's reorder window, so
// bonds barely overlap. Here the loop body is arithmetic only, with no branch, so bonds overlap
// and the compiler vectorises it. The expressions and their order are evaluateBeamBond's at zero
// damage, so each output has its bits; a bond whose angles leave the shortcuts' ranges
// (bondRotationAngle's series, wrapAngle's |x| < 3) is flagged, and its caller evaluates it with
// the general form.
#include <cstdint>

namespace chipdem {

struct BeamBlock {
  static constexpr int kSize = 32;
  // Inputs: x_j - x_i, v_j - v_i, the discs' rotations and spins, the rest direction and
  // length, and the bond type's constants (BeamSectionConstants, the damping time).
  double rx[kSize], ry[kSize], vx[kSize], vy[kSize];
  double theta_i[kSize], theta_j[kSize], omega_i[kSize], omega_j[kSize];
  double dir_x[kSize], dir_y[kSize], rest_length[kSize];
  double axial_rigidity[kSize], bending_rigidity[kSize], damping_time[kSize];
  double inv_area[kSize], bending_stress_factor[kSize], shear_stress_factor[kSize];
  // Outputs (BeamBondResult's fields of an undamaged bond; the damaged stresses are these).
  double fx[kSize], fy[kSize], torque_i[kSize], torque_j[kSize], dissipation_power[kSize];
  double max_normal[kSize], min_normal[kSize], shear[kSize];
  // The term of the disc stress at either end (fibrePlaneTerm of -rel/2 and the force on j).
  double stress_transverse[kSize], stress_shear[kSize];
  // Not 0: outside the shortcuts' ranges (or not finite); the outputs above are not the law's.
  double general[kSize];  // a double, not a bool: the loop vectorises with SSE2
};

// Bonds 0 .. n-1 of the block; fibre: the fibre direction (the disc-stress terms). Compiled
// for AVX2 and for the baseline, picked when the program starts (the same bits: no FMA).
void evaluateUndamagedBlock(BeamBlock& b, int n, double fibre_x, double fibre_y);

}  // namespace chipdem
