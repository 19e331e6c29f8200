#include "engine/world/disc_stress.h"

#include <cmath>

#include "engine/world/bond_state.h"

namespace chipdem {

bool discStressNeeded(const World& w) {
  for (const BeamSection& s : w.bonds.sections)
    if (s.failure_rule != FailureRule::BondStress) return true;
  return false;
}

PlaneStress discStress(const World& w, std::int32_t q, long tool_candidate) {
  const ParticleArrays& p = w.particles;
  const BondArrays& b = w.bonds;
  const PairList& c = w.pairs;
  double sxx = 0, syy = 0, sxy = 0, syx = 0;  // sum of r (x) f
  auto add = [&](double rx, double ry, double fx, double fy) {
    sxx += rx * fx;
    syy += ry * fy;
    sxy += rx * fy;
    syx += ry * fx;
  };
  // A bond acts at its midpoint: from either end r (x) f = -(x_j - x_i)/2 (x) f_j.
  for (std::int32_t e = w.bond_offset[q]; e < w.bond_offset[q + 1]; ++e) {
    const std::int32_t k = w.bond_incidence[e] >> 1;
    if (b.broken[k]) continue;
    const std::int32_t i = b.i[k], j = b.j[k];
    const Vec2 f = evaluateBond(w, k).force_on_j;
    add(-0.5 * (p.x[j] - p.x[i]), -0.5 * (p.y[j] - p.y[i]), f.x(), f.y());
  }
  // A contact acts mid-overlap, at arm_i along n from i and arm_j against n from j: both ends
  // give -arm n (x) f_j.
  for (std::int32_t e = c.offset[q]; e < c.offset[q + 1]; ++e) {
    const std::int32_t o = c.incidence[e] >> 1;
    const bool is_j = c.incidence[e] & 1;
    if (c.force_x[o] == 0 && c.force_y[o] == 0) continue;
    const std::int32_t i = c.i[o], j = c.j[o];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double overlap = p.radius[i] + p.radius[j] - dist;
    const double arm = (is_j ? p.radius[j] : p.radius[i]) - 0.5 * overlap;
    add(-arm * dx / dist, -arm * dy / dist, c.force_x[o], c.force_y[o]);
  }
  if (tool_candidate >= 0 && w.tool.candidate_touching[tool_candidate])
    add(w.tool.candidate_lever_x[tool_candidate], w.tool.candidate_lever_y[tool_candidate],
        w.tool.candidate_fx[tool_candidate], w.tool.candidate_fy[tool_candidate]);
  const double inv_volume = 1 / discCellVolume(p.radius[q], w.thickness);
  return {sxx * inv_volume, syy * inv_volume, sxy * inv_volume, syx * inv_volume};
}

}  // namespace chipdem
