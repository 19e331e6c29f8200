#include "engine/laws/beam_block.h"

#include <algorithm>
#include <cmath>

#include "engine/laws/beam_bond.h"

namespace chipdem {

namespace {

// kAtanEighthHi / Lo's entry k as a sum of selects, one per entry (vectorised: a lookup would
// not be, nor a chain of nine selects); adding the zeros changes no bit.
struct AtanEighths {
  static double pick(const double (&v)[9], double k) {
    double entry = 0;
    for (int e = 1; e <= 8; ++e) entry += k == e ? v[e] : 0.0;
    return entry;
  }
  static double hi(double k) { return pick(kAtanEighthHi, k); }
  static double lo(double k) { return pick(kAtanEighthLo, k); }
};

// The law of bonds 0 .. n-1. kTurned: bondRotationAngle's whole range (|y| <= x, its reduction
// about an eighth); else only its first part, the series on t (|y| <= x / 8), whose result
// is the reduction's at k = 0 bit for bit, without its division and selects.
template <bool kTurned>
[[gnu::always_inline]] inline void evaluateBlockLaw(BeamBlock& b, int n, double fibre_x, double fibre_y) {
  for (int m = 0; m < n; ++m) {
    const double L = std::sqrt(b.rx[m] * b.rx[m] + b.ry[m] * b.ry[m]);
    const double inv_L = 1 / L, inv_L0 = 1 / b.rest_length[m];
    const double ex = b.rx[m] * inv_L, ey = b.ry[m] * inv_L;
    // bondRotationAngle, with its range as a flag.
    const double y = b.dir_x[m] * ey - b.dir_y[m] * ex, x = b.dir_x[m] * ex + b.dir_y[m] * ey;
    const bool in_range = std::abs(y) <= (kTurned ? x : 0.125 * x);
    const double t = y / x;
    double phi;
    if constexpr (kTurned) {
      const double k = atanEighth(std::abs(t));
      phi = reducedAtan(t, k, AtanEighths::hi(k), AtanEighths::lo(k));
    } else {
      phi = std::copysign(atanSeries(std::abs(t)), t);
    }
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
    b.axial_stress[m] = axial_stress;
    const double shear_force = (moment_i_elastic + moment_j_elastic) * inv_L0;
    b.shear[m] = std::abs(shear_force) * b.shear_stress_factor[m];
    b.dissipation_power[m] =
        tau * (k_axial * stretch_rate * stretch_rate +
               4 * k_bend * (psi_i_rate * psi_i_rate + psi_i_rate * psi_j_rate + psi_j_rate * psi_j_rate));
    // fibrePlaneTerm(-rel / 2, f): the bond acts at its midpoint.
    const double r2 = fibre_x * (-0.5 * b.ry[m]) - fibre_y * (-0.5 * b.rx[m]);
    b.stress_transverse[m] = r2 * (fibre_x * fy - fibre_y * fx);
    b.stress_shear[m] = r2 * (fibre_x * fx + fibre_y * fy);
    b.general[m] = in_range & wrapped ? 0.0 : 1.0;
  }
}

// Bond m's law inputs into place q of a side block; copyOutputs brings q's outputs back to m.
void copyInputs(const BeamBlock& from, int m, BeamBlock& to, int q) {
  for (auto field : {&BeamBlock::rx, &BeamBlock::ry, &BeamBlock::vx, &BeamBlock::vy, &BeamBlock::theta_i,
                     &BeamBlock::theta_j, &BeamBlock::omega_i, &BeamBlock::omega_j, &BeamBlock::dir_x,
                     &BeamBlock::dir_y, &BeamBlock::rest_length, &BeamBlock::axial_rigidity,
                     &BeamBlock::bending_rigidity, &BeamBlock::damping_time, &BeamBlock::inv_area,
                     &BeamBlock::bending_stress_factor, &BeamBlock::shear_stress_factor})
    (to.*field)[q] = (from.*field)[m];
}

void copyOutputs(const BeamBlock& from, int q, BeamBlock& to, int m) {
  for (auto field : {&BeamBlock::fx, &BeamBlock::fy, &BeamBlock::torque_i, &BeamBlock::torque_j,
                     &BeamBlock::dissipation_power, &BeamBlock::max_normal, &BeamBlock::min_normal,
                     &BeamBlock::axial_stress, &BeamBlock::shear, &BeamBlock::stress_transverse, &BeamBlock::stress_shear,
                     &BeamBlock::general})
    (to.*field)[m] = (from.*field)[q];
}

}  // namespace

// Two passes: the series' range for all (most bonds turn by less than 7 degrees), then the
// flagged ones again with the reduction (a cut's chip turns a few in a hundred by more), so
// the others do not pay its division and selects.
__attribute__((target_clones("avx512f", "avx2", "default")))
void evaluateUndamagedBlock(BeamBlock& b, int n, double fibre_x, double fibre_y) {
  evaluateBlockLaw<false>(b, n, fibre_x, fibre_y);
  int flagged[BeamBlock::kSize];
  int count = 0;
  for (int m = 0; m < n; ++m)
    if (b.general[m] != 0) flagged[count++] = m;
  if (count == 0) return;
  BeamBlock side;
  for (int q = 0; q < count; ++q) copyInputs(b, flagged[q], side, q);
  evaluateBlockLaw<true>(side, count, fibre_x, fibre_y);
  for (int q = 0; q < count; ++q) copyOutputs(side, q, b, flagged[q]);
}

namespace {

// A bond type's value from a table of three, as a select on the type (0, 1 or 2): the table
// held in locals, so that the loop vectorises (loads under the select would not).
struct ByType {
  double of0, of1, of2;
  explicit ByType(const double (&v)[3]) : of0(v[0]), of1(v[1]), of2(v[2]) {}
  double operator()(double type) const { return type == 0 ? of0 : type == 1 ? of1 : of2; }
};

}  // namespace

// Selects only: with products in the same loop GCC would compute each product for all three
// types and select among them.
__attribute__((target_clones("avx512f", "avx2", "default")))
void selectTypeConstants(BeamBlock& b, int n, const BlockTypeTable& table) {
  const ByType axial(table.axial_rigidity), bending(table.bending_rigidity), damping(table.damping_time);
  const ByType inv_area(table.inv_area), bending_stress(table.bending_stress_factor);
  const ByType shear_stress(table.shear_stress_factor);
  const ByType normal(table.normal), shear(table.shear), compressive(table.compressive);
  const ByType hashin(table.hashin);
  for (int m = 0; m < n; ++m) {
    const double t = b.type[m];
    b.axial_rigidity[m] = axial(t);
    b.bending_rigidity[m] = bending(t);
    b.damping_time[m] = damping(t);
    b.inv_area[m] = inv_area(t);
    b.bending_stress_factor[m] = bending_stress(t);
    b.shear_stress_factor[m] = shear_stress(t);
    b.normal_r[m] = normal(t);
    b.shear_r[m] = shear(t);
    b.compressive_r[m] = compressive(t);
    b.on_discs[m] = hashin(t);
  }
}

__attribute__((target_clones("avx512f", "avx2", "default")))
void screenBlockFailures(BeamBlock& b, int n) {
  for (int m = 0; m < n; ++m) {
    // compressionIndex, and failureIndex's larger of the two ratios (its comparison, its order).
    const double compression = -b.axial_stress[m] * b.compressive_r[m];
    const double tensile = (b.max_normal[m] < 0 ? 0.0 : b.max_normal[m]) * b.normal_r[m];
    const double shear = b.shear[m] * b.shear_r[m];
    const double bond_stress = shear > tensile ? shear : tensile;
    // hashinTerms(...).index(): std::max(x, 0.0) is x < 0 ? 0 : x.
    const double opening = (b.disc_transverse[m] < 0 ? 0.0 : b.disc_transverse[m]) * b.normal_r[m];
    const double sliding = std::abs(b.disc_shear[m]) * b.shear_r[m];
    const double hashin = std::sqrt(opening * opening + sliding * sliding);
    const double index = b.on_discs[m] != 0 ? hashin : bond_stress;
    b.index[m] = index;
    const bool quiet = (b.general[m] == 0) & (b.peak[m] <= 1) & (index < 1) & (compression < 1);
    b.quiet[m] = quiet ? 1.0 : 0.0;
  }
}

}  // namespace chipdem
