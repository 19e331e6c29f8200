#pragma once
// The beam law (beam_bond.h) of undamaged bonds evaluated a block at a time, one array per
// quantity. Why: a bond's evaluation is one long chain of dependent operations, and inside the
// bond loop (gathers, failure rules, scatters) one bond fills the core's reorder window, so
// bonds barely overlap. Here the loop body is arithmetic only, with no branch, so bonds overlap
// and the compiler vectorises it. The expressions and their order are evaluateBeamBond's at zero
// damage, so each output has its bits; a bond whose angles leave the shortcuts' ranges
// (bondRotationAngle's series, wrapAngle's |x| < 3) is flagged, and its caller evaluates it with
// the general form.
#include <cmath>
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

// Bonds 0 .. n-1 of the block; fibre: the fibre direction (the disc-stress terms).
inline void evaluateUndamagedBlock(BeamBlock& b, int n, double fibre_x, double fibre_y) {
  for (int m = 0; m < n; ++m) {
    const double L = std::sqrt(b.rx[m] * b.rx[m] + b.ry[m] * b.ry[m]);
    const double inv_L = 1 / L, inv_L0 = 1 / b.rest_length[m];
    const double ex = b.rx[m] * inv_L, ey = b.ry[m] * inv_L;
    // bondRotationAngle's series, with its range as a flag.
    const double y = b.dir_x[m] * ey - b.dir_y[m] * ex, x = b.dir_x[m] * ex + b.dir_y[m] * ey;
    const bool in_series = std::abs(y) <= 0.125 * x;
    const double t = y / x, t2 = t * t;
    const double series =
        -1.0 / 3 + t2 * (1.0 / 5 + t2 * (-1.0 / 7 + t2 * (1.0 / 9 + t2 * (-1.0 / 11 + t2 * (1.0 / 13 +
        t2 * (-1.0 / 15 + t2 * (1.0 / 17)))))));
    const double phi = std::copysign(t + t * (t2 * series), t);
    const double phi_rate = (b.vx[m] * -ey + b.vy[m] * ex) * inv_L;
    const double stretch = L - b.rest_length[m];
    const double stretch_rate = b.vx[m] * ex + b.vy[m] * ey;
    const double angle_i = b.theta_i[m] - phi, angle_j = b.theta_j[m] - phi;
    const bool wrapped = (std::abs(angle_i) < 3.0) & (std::abs(angle_j) < 3.0);  // & not &&: no branch
    const double psi_i = angle_i + 0.0, psi_j = angle_j + 0.0;
    const double psi_i_rate = b.omega_i[m] - phi_rate, psi_j_rate = b.omega_j[m] - phi_rate;
    const double k_axial = b.axial_rigidity[m] * inv_L0;
    const double k_bend = b.bending_rigidity[m] * inv_L0;
    const double tau = b.damping_time[m];
    const double axial_elastic = k_axial * stretch;
    const double moment_i_elastic = k_bend * (4 * psi_i + 2 * psi_j);
    const double moment_j_elastic = k_bend * (2 * psi_i + 4 * psi_j);
    const double axial = axial_elastic + tau * k_axial * stretch_rate;
    const double moment_i = moment_i_elastic + tau * k_bend * (4 * psi_i_rate + 2 * psi_j_rate);
    const double moment_j = moment_j_elastic + tau * k_bend * (2 * psi_i_rate + 4 * psi_j_rate);
    const double transverse = (moment_i + moment_j) * inv_L;
    const double fx = -axial * ex + transverse * -ey, fy = -axial * ey + transverse * ex;
    b.fx[m] = fx;
    b.fy[m] = fy;
    b.torque_i[m] = -moment_i;
    b.torque_j[m] = -moment_j;
    const double bending_stress =
        std::max(std::abs(moment_i_elastic), std::abs(moment_j_elastic)) * b.bending_stress_factor[m];
    const double axial_stress = axial_elastic * b.inv_area[m];
    b.max_normal[m] = axial_stress + bending_stress;
    b.min_normal[m] = axial_stress - bending_stress;
    const double shear_force = (moment_i_elastic + moment_j_elastic) * inv_L0;
    b.shear[m] = std::abs(shear_force) * b.shear_stress_factor[m];
    b.dissipation_power[m] =
        tau * (k_axial * stretch_rate * stretch_rate +
               4 * k_bend * (psi_i_rate * psi_i_rate + psi_i_rate * psi_j_rate + psi_j_rate * psi_j_rate));
    // fibrePlaneTerm(-rel / 2, f): the bond acts at its midpoint.
    const double r2 = fibre_x * (-0.5 * b.ry[m]) - fibre_y * (-0.5 * b.rx[m]);
    b.stress_transverse[m] = r2 * (fibre_x * fy - fibre_y * fx);
    b.stress_shear[m] = r2 * (fibre_x * fx + fibre_y * fy);
    b.general[m] = in_series & wrapped ? 0.0 : 1.0;
  }
}

}  // namespace chipdem
