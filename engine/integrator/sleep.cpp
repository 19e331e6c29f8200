#include "engine/integrator/sleep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace chipdem {
namespace {

// Farthest centre distance at which two discs act on each other (touching, or bonded and
// stretched up to 10 %).
double interactionRange(const World& w) {
  double r_max = 0, l_max = 0;
  for (const double r : w.particles.radius) r_max = std::max(r_max, r);
  for (const auto& g : w.bonds.rest_geometries) l_max = std::max(l_max, g.length);
  return 1.1 * std::max(2 * r_max, l_max);
}

// A loaded disc is one even while asleep (the load wakes it); otherwise only awake discs move.
bool isDisturbance(const ParticleArrays& p, std::size_t i, double v_sq) {
  const ParticleArrays::ExternalLoad* load = p.externalLoad(static_cast<std::int32_t>(i));
  if (load && (load->fx != 0 || load->fy != 0 || load->torque != 0)) return true;
  if (p.asleep[i]) return false;
  const double spin = p.omega[i] * p.radius[i];
  if (p.clamped[i]) return p.vx[i] != 0 || p.vy[i] != 0 || p.omega[i] != 0;  // prescribed motion
  return p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] > v_sq || spin * spin > v_sq;
}

}  // namespace

SleepController::SleepController(const World& w, const SleepParams& s, double time_step)
    : params_(s) {
  if (!s.enabled) return;
  const double range = interactionRange(w);
  if (s.wake_distance < 2 * range)
    throw std::invalid_argument(
        "numerics.sleep_wake_distance_um = " + std::to_string(s.wake_distance * 1e6) +
        " is shorter than two interaction ranges (" + std::to_string(2 * range * 1e6) +
        " um): a disturbance would reach sleeping discs between two activity passes");
  interval_ = std::max(1L, static_cast<long>(std::floor(0.5 * s.wake_distance / range)));
  tool_travel_ = w.tool.velocity.norm() * time_step * interval_;
}

bool SleepController::pass(World& w, const StaggeredVector<double>& x_at_build,
                           const StaggeredVector<double>& y_at_build, double& sleeping_max_disp_sq) {
  ParticleArrays& p = w.particles;
  const std::size_t n = p.size();
  sleeping_max_disp_sq = 0;
  if (n == 0) return false;
  // Cells of at least the wake distance: a disc within it of a disturbance is in one of the
  // 3 x 3 cells around it. At most about 4 cells per disc (flung fragments widen the box).
  double x_lo = p.x[0], x_hi = p.x[0], y_lo = p.y[0], y_hi = p.y[0];
  for (std::size_t i = 1; i < n; ++i) {
    x_lo = std::min(x_lo, p.x[i]); x_hi = std::max(x_hi, p.x[i]);
    y_lo = std::min(y_lo, p.y[i]); y_hi = std::max(y_hi, p.y[i]);
  }
  double h = params_.wake_distance;
  long nx = 0, ny = 0;
  while (true) {
    nx = static_cast<long>((x_hi - x_lo) / h) + 1;
    ny = static_cast<long>((y_hi - y_lo) / h) + 1;
    if (static_cast<double>(nx) * ny <= 4.0 * n + 64) break;
    h *= 2;
  }
  auto cellOf = [&](std::size_t i, long& cx, long& cy) {
    cx = std::min(nx - 1, static_cast<long>((p.x[i] - x_lo) / h));
    cy = std::min(ny - 1, static_cast<long>((p.y[i] - y_lo) / h));
  };
  hot_.assign(static_cast<std::size_t>(nx * ny), 0);
  const double v_sq = params_.speed_threshold * params_.speed_threshold;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isDisturbance(p, i, v_sq)) continue;
    long cx, cy;
    cellOf(i, cx, cy);
    hot_[cy * nx + cx] = 1;
  }
  // The tool's box grown by the wake distance and by its travel until the next pass.
  const bool has_tool = w.tool.shape.has_value();
  Vec2 lo(0, 0), hi(0, 0);
  if (has_tool) {
    lo = w.tool.position + w.tool.shape->boundsMin();
    hi = w.tool.position + w.tool.shape->boundsMax();
  }
  const double tool_reach = params_.wake_distance + tool_travel_;
  bool changed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.asleep[i] == kLeftDomain) continue;  // out of the model for good
    long cx, cy;
    cellOf(i, cx, cy);
    bool awake = false;
    for (long gy = std::max(0L, cy - 1); gy <= std::min(ny - 1, cy + 1) && !awake; ++gy)
      for (long gx = std::max(0L, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx)
        if (hot_[gy * nx + gx]) { awake = true; break; }
    if (!awake && has_tool) {
      const double dx = std::max({lo.x() - p.x[i], 0.0, p.x[i] - hi.x()});
      const double dy = std::max({lo.y() - p.y[i], 0.0, p.y[i] - hi.y()});
      awake = dx * dx + dy * dy <= tool_reach * tool_reach;
    }
    if (!awake) {
      const double dx = p.x[i] - x_at_build[i], dy = p.y[i] - y_at_build[i];
      sleeping_max_disp_sq = std::max(sleeping_max_disp_sq, dx * dx + dy * dy);
    }
    const std::uint8_t asleep = awake ? 0 : 1;
    if (asleep == p.asleep[i]) continue;
    changed = true;
    p.asleep[i] = asleep;
    if (!asleep) continue;
    if (!p.clamped[i]) {  // the kinetic energy it had goes to damping
      const double inertia = 0.5 * p.mass[i] * p.radius[i] * p.radius[i];
      p.damping_dissipated[i] += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                                 0.5 * inertia * p.omega[i] * p.omega[i];
    }
    p.vx[i] = p.vy[i] = p.omega[i] = 0;
    p.fx[i] = p.fy[i] = p.torque[i] = 0;
  }
  return changed;
}

void buildActiveSets(const World& w, ActiveSets& a) {
  const ParticleArrays& p = w.particles;
  a.particles.clear();
  a.bonds.clear();
  a.pairs.clear();
  a.all = std::none_of(p.asleep.begin(), p.asleep.end(), [](std::uint8_t s) { return s != 0; });
  if (a.all) return;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.asleep[i]) a.particles.push_back(static_cast<std::int32_t>(i));
  const BondArrays& b = w.bonds;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (!b.broken[k] && (!p.asleep[b.i[k]] || !p.asleep[b.j[k]]))
      a.bonds.push_back(static_cast<std::int32_t>(k));
  buildActivePairs(w, a);
}

void buildActivePairs(const World& w, ActiveSets& a) {
  a.pairs.clear();
  if (a.all) return;
  const ParticleArrays& p = w.particles;
  const PairList& c = w.pairs;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (!p.asleep[c.i[k]] || !p.asleep[c.j[k]]) a.pairs.push_back(static_cast<std::int32_t>(k));
}

}  // namespace chipdem
