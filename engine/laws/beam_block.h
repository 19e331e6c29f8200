#pragma once
// The beam law (beam_bond.h) of undamaged bonds evaluated a block at a time, one array per
// quantity. Why: a bond's evaluation is one long chain of dependent operations, and inside the
// bond loop (gathers, failure rules, scatters) one bond fills the core's reorder window, so
// bonds barely overlap. Here the loop body is arithmetic only, with no branch, so bonds overlap
// and the compiler vectorises it. The expressions and their order are evaluateBeamBond's at zero
// damage, so each output has its bits; a bond whose angles leave the shortcuts' ranges
// (bondRotationAngle's |y| <= x, wrapAngle's |x| < 3) is flagged, and its caller evaluates it with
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
  double max_normal[kSize], min_normal[kSize], axial_stress[kSize], shear[kSize];
  // The term of the disc stress at either end (fibrePlaneTerm of -rel/2 and the force on j).
  double stress_transverse[kSize], stress_shear[kSize];
  // Not 0: outside the shortcuts' ranges (or not finite); the outputs above are not the law's.
  double general[kSize];  // a double, not a bool: the loop vectorises with SSE2

  // The failure screen's inputs (screenBlockFailures): the bond type (0, 1, 2), the bond's
  // largest failure index so far and the traction its HashinMatrix rule reads
  // (bondFibrePlaneStress), Pa; the type's strengths as reciprocals, 1/Pa, of its rule's two
  // (normal_r: tensile or Y_T, shear_r: shear or S12; StrengthReciprocals) and of crushing, and
  // its rule (on_discs 1: HashinMatrix, 0: BondStress).
  double type[kSize], peak[kSize], disc_transverse[kSize], disc_shear[kSize];
  double normal_r[kSize], shear_r[kSize], compressive_r[kSize], on_discs[kSize];
  // Its outputs: the failure index under the type's rule, and not 0 when the bond stays quiet:
  // in the shortcuts' ranges, undamaged (peak at most 1) and below 1 in both the rule's and the
  // crushing index (of the axial stress) (the block's outputs are then the bond's, and only its
  // peak may grow).
  double index[kSize], quiet[kSize];
};

// Per bond type (0, 1, 2), the block's constants: the law's (BeamSectionConstants, the damping
// time) and the failure screen's (the reciprocals its rule reads, StrengthReciprocals: tensile
// and shear for BondStress, transverse and in-plane shear for HashinMatrix; compressive; hashin:
// 1 for HashinMatrix).
struct BlockTypeTable {
  double axial_rigidity[3], bending_rigidity[3], damping_time[3];
  double inv_area[3], bending_stress_factor[3], shear_stress_factor[3];
  double normal[3], shear[3], compressive[3], hashin[3];
};

// Each bond's type constants from the table, by its `type`: a loop of selects, cheaper than a
// copy per bond in the scalar fill.
void selectTypeConstants(BeamBlock& b, int n, const BlockTypeTable& table);

// Bonds 0 .. n-1 of the block; fibre: the fibre direction (the disc-stress terms). Compiled
// for AVX-512, AVX2 and the baseline, picked when the program starts (the same bits: no FMA,
// see -ffp-contract=off; AVX-512F's FMAs would otherwise be contracted).
void evaluateUndamagedBlock(BeamBlock& b, int n, double fibre_x, double fibre_y);

// After evaluateUndamagedBlock: each bond's failure index (failureIndex, or hashinFailureIndex
// on the discs' traction) and whether it is quiet, bit for bit the scalar rules' numbers. Why:
// nine bonds in ten are quiet in a cut, and the scalar loop then only adds their terms.
void screenBlockFailures(BeamBlock& b, int n);

}  // namespace chipdem
