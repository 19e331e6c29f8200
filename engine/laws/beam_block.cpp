#include "engine/laws/beam_block.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

__attribute__((target_clones("avx2", "default")))
void evaluateUndamagedBlock(BeamBlock& b, int n, double fibre_x, double fibre_y) {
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
