#include "engine/run/summarise_run.h"

#include <cmath>
#include <sstream>

#include "engine/probes/force_target.h"
#include "engine/run/steady_force_stop.h"

namespace chipdem {
namespace {

void countBroken(const BondArrays& b, double near_tool, RunSummary& s) {
  long near = 0;
  for (std::size_t e = 0; e < b.failed_bond.size(); ++e) {
    if (b.failed_mode[e] == static_cast<std::uint8_t>(FailureMode::Outflow)) continue;  // not a failure
    ++s.bonds_broken;
    if (b.failed_damage[e] == 0) ++s.bonds_broken_undamaged;
    if (std::hypot(b.failed_tool_dx[e], b.failed_tool_dy[e]) <= near_tool) ++near;
    switch (static_cast<BondType>(b.type[b.failed_bond[e]])) {
      case BondType::Fibre: ++s.bonds_broken_fibre; break;
      case BondType::Matrix: ++s.bonds_broken_matrix; break;
      case BondType::Interface: ++s.bonds_broken_interface; break;
    }
    const auto mode = static_cast<FailureMode>(b.failed_mode[e]);
    if (mode == FailureMode::Tensile) ++s.bonds_broken_tensile;
    if (mode == FailureMode::Shear) ++s.bonds_broken_shear;
    if (mode == FailureMode::Compressive) ++s.bonds_broken_compressive;
  }
  s.bonds_broken_near_tool_share = s.bonds_broken > 0 ? double(near) / double(s.bonds_broken) : 0.0;
}

long chipParticles(const World& w, double surface_y) {
  long n = 0;
  for (std::size_t i = 0; i < w.particles.size(); ++i)
    if (w.particles.y[i] > surface_y + w.particles.radius[i]) ++n;
  return n;
}

// Discs gone through the outflow boundary, all slower than the bound (a faster one stops the run).
std::string outflowMessage(const RunSummary& sum, const OutflowAccount& out) {
  std::ostringstream s;
  s.precision(3);
  s << sum.discs_outflow << " discs left through the outflow boundary, carrying "
    << sum.outflow_energy_J_per_mm << " J/mm; the fastest, disc " << out.fastest_disc
    << " at step " << out.fastest_step << ", at " << out.fastest_speed
    << " m/s, within the bound of " << sum.outflow_speed_bound_m_per_s
    << " m/s for ejection by brittle failure (fibre recoil, docs/accuracy.md)";
  return s.str();
}

// Returns the samples in the steady part of the cut: [f L, L] of a cut stopped at L, as for a cut
// asked to be L long; that of the whole cut as the geometry gives it otherwise.
long summariseForces(const RunContext& run, const ForceSeries& series, const std::optional<double>& resolved_at_mm,
                     RunSummary& sum) {
  const CuttingGeometry& g = run.geometry();
  const ForceTarget target = forceTargetOf(run.scene);
  const double to_mm = resolved_at_mm ? *resolved_at_mm : g.cut_length * 1e3;
  const double from_mm = resolved_at_mm ? steadyWindowFromMm(target.steady_start_fraction, to_mm)
                                        : g.steady_state_from_cut * 1e3;
  const ForceResolution r = forceResolution(target, series.cut_length_mm, series.F_c, series.F_t, from_mm, to_mm);
  sum.mean_F_c_N_per_mm = r.F_c.mean;
  sum.std_F_c_N_per_mm = r.F_c.std_dev;
  sum.mean_F_t_N_per_mm = r.F_t.mean;
  sum.std_F_t_N_per_mm = r.F_t.std_dev;
  sum.steady_samples = r.F_c.samples;
  sum.steady_window_from_mm = r.from_mm;
  sum.steady_window_to_mm = r.to_mm;
  sum.sem_F_c_N_per_mm = r.sem_F_c;
  sum.sem_F_t_N_per_mm = r.sem_F_t;
  sum.force_sem_share = r.sem_share;
  return r.F_c.samples;
}

void summariseFracture(const Simulation& sim, double per_mm, RunSummary& sum) {
  const FractureAccount& fracture = sim.fracture();
  sum.fracture_mode_I_J_per_mm = fracture.mode_I * per_mm;
  sum.fracture_mode_II_J_per_mm = fracture.mode_II * per_mm;
  sum.fracture_crushing_J_per_mm = fracture.crushing * per_mm;
  sum.fracture_released_J_per_mm = fracture.released * per_mm;
  sum.boundary_absorbed_J_per_mm = sim.energy().boundary_absorbed * per_mm;
}

void summariseCost(const RunContext& run, const RunTotals& totals, RunSummary& sum) {
  const World& w = run.world();
  sum.particles = static_cast<long>(w.particles.size());
  sum.bonds = static_cast<long>(w.bonds.size());
  sum.steps = run.sim.steps();
  sum.active_particle_steps = run.sim.activeParticleSteps();
  sum.time_step_s = run.setup.params.time_step;
  sum.simulated_time_s = run.sim.time();
  sum.wall_time_s = totals.wall_s;
  sum.particle_steps_per_s = totals.wall_s > 0 ? double(sum.particles) * sum.steps / totals.wall_s : 0;
  sum.max_threads = totals.max_threads;
  sum.all_threads_step_share = totals.all_threads_step_share;
  sum.mass_scaling_factor = run.scene.numerics.mass_scaling_factor;
}

void summariseOutflow(const RunContext& run, double per_mm, RunSummary& sum) {
  const OutflowAccount& outflow = run.sim.outflow();
  sum.discs_outflow = outflow.discs;
  sum.outflow_mass_kg_per_mm = outflow.mass * per_mm;
  sum.outflow_momentum_N_s_per_mm = {outflow.momentum_x * per_mm, outflow.momentum_y * per_mm};
  sum.outflow_energy_J_per_mm = outflow.energy * per_mm;
  sum.fastest_outflow_m_per_s = outflow.fastest_speed;
  sum.outflow_speed_bound_m_per_s = run.setup.params.outflow.speed_bound;
  if (sum.status == RunStatus::Completed && outflow.discs > 0) sum.message = outflowMessage(sum, outflow);
}

}  // namespace

void summariseRun(const RunContext& run, const ForceSampler& forces, const RunTotals& totals, RunSummary& sum) {
  const CuttingGeometry& g = run.geometry();
  const double per_mm = 1e-3 / g.thickness;
  const long steady_samples = summariseForces(run, forces.series(), totals.resolved_at_mm, sum);
  countBroken(run.world().bonds, 2 * run.scene.cut.depth_of_cut_mm * 1e-3, sum);
  summariseFracture(run.sim, per_mm, sum);
  summariseCost(run, totals, sum);
  sum.energy_balance_error = forces.balanceError();
  sum.chip_particles = chipParticles(run.world(), g.workpiece_height);
  summariseOutflow(run, per_mm, sum);
  sum.frames = run.writer.frames();
  if (sum.status == RunStatus::Completed && steady_samples == 0 && sum.message.empty())
    sum.message = "no force sample in the steady part of the cut";
}

}  // namespace chipdem
