#include "engine/run/cutting_run.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "engine/io/checkpoint.h"
#include "engine/io/run_writer.h"
#include "engine/probes/steady_state.h"
#include "engine/run/cutting_setup.h"
#include "engine/run/diagnostics.h"
#include "engine/run/domain.h"
#include "engine/run/parallel.h"
#include "engine/run/progress.h"
#include "engine/run/thread_tuner.h"

namespace chipdem {
namespace {

struct ForceSeries {
  std::vector<double> cut_length_mm, F_c, F_t;
};

// Sums the tool reaction over the steps of one sample interval.
struct SampleAccumulator {
  double F_c = 0, F_t = 0;
  long steps = 0;
  void add(const Vec2& force_on_tool) {
    F_c += -force_on_tool.x();  // opposing the tool's motion (+x)
    F_t += force_on_tool.y();   // pushing the tool away from the machined surface
    ++steps;
  }
};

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


long stepsPer(double interval_s, double dt) {
  return std::max(1L, static_cast<long>(std::llround(interval_s / dt)));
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

}  // namespace

RunOutcome runCut(const SceneSpec& scene, const RunOptions& opt) {
  namespace fs = std::filesystem;
  RunOutcome out;
  out.h5_path = (fs::path(opt.out_dir) / "run.h5").string();
  out.xdmf_path = (fs::path(opt.out_dir) / "run.xdmf").string();
  auto info = [&](const std::string& s) { if (opt.info) opt.info(s); };

  checkRunSize(estimateRunSize(scene, omp_get_max_threads()), scene, opt.size_limits, machineMemoryBytes());
  CuttingSetup setup = buildCuttingSetup(scene);
  World& w = setup.world;
  const CuttingGeometry& g = setup.geometry;
  const double dt = setup.params.time_step;
  // Results do not depend on the thread count, only the speed does: small scenes run on one
  // thread, and by default the run times one thread against all of them as it goes.
  if (scene.numerics.threads > 0)
    omp_set_num_threads(scene.numerics.threads);
  else if (static_cast<long>(w.particles.size()) < kParallelMinParticles)
    omp_set_num_threads(1);
  const int max_threads = omp_get_max_threads();
  const bool tune_threads = scene.numerics.threads == 0 && max_threads > 1;
  ThreadTuner tuner(tune_threads ? max_threads : 1);
  int team = max_threads;
  {
    const RunSize size = measureRunSize(setup, max_threads);
    checkRunSize(size, scene, opt.size_limits, machineMemoryBytes());
    std::ostringstream s;
    s << describeRunSize(size) << "; critical step " << setup.critical.time_step << " s x safety "
      << scene.numerics.time_step_safety_factor << " -> time step " << dt << " s";
    if (scene.numerics.mass_scaling_factor != 1)
      s << "; mass scaling x" << scene.numerics.mass_scaling_factor;
    info(s.str());
  }

  const std::string checkpoint_path = (fs::path(opt.out_dir) / "checkpoint.h5").string();
  CheckpointHeader header;
  header.program_version = CHIPDEM_VERSION;
  header.scene_hash = hex64(fnv1a(opt.resolved_scene_toml));
  header.resolved_toml = opt.resolved_scene_toml;
  header.scene_source = opt.scene_source;
  header.preset = scene.preset;
  RunLoopState loop;
  SimulationState sim_state;
  std::unique_ptr<RunWriter> writer_ptr;
  if (opt.resume) {
    const CheckpointHeader stored = readCheckpointHeader(checkpoint_path);
    if (stored.scene_hash != header.scene_hash)
      throw CheckpointError("checkpoint " + checkpoint_path +
                            " was written for another scene than the one being resumed");
    header.scene_source = stored.scene_source;
  }

  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(w, setup.params);
  sim.enablePhaseTimes(opt.phase_times);
  if (opt.resume) {
    try {
      readCheckpointState(checkpoint_path, w, sim_state, loop);
      sim.restoreState(sim_state);
    } catch (const std::invalid_argument& e) {
      throw CheckpointError("checkpoint " + checkpoint_path + ": " + e.what());
    }
    RunWriter::Resume r;
    r.frames = loop.frames;
    r.samples = loop.samples;
    r.frame_times = loop.frame_times;
    r.thickness_m = g.thickness;
    r.resolved_toml = opt.resolved_scene_toml;
    try {
      writer_ptr = std::make_unique<RunWriter>(out.h5_path, r);
    } catch (const SceneMismatch& e) {
      throw CheckpointError("checkpoint " + checkpoint_path + " belongs to another scene than " +
                            out.h5_path + " (copied from another run folder?)");
    } catch (const h5::IoError& e) {  // the run file is an input here: damaged or missing
      const std::string what = e.what();
      throw CheckpointError("cannot resume " + out.h5_path + ": " +
                            (what.find(out.h5_path) == std::string::npos ? what + " (the file is damaged)" : what));
    }
    std::ostringstream s;
    s << "resuming from " << checkpoint_path << " at step " << sim.steps() << ", t = "
      << sim.time() * 1e6 << " us";
    info(s.str());
  } else {
    std::error_code ec;  // a checkpoint of an earlier run in this folder no longer applies
    fs::remove(checkpoint_path, ec);
    writer_ptr = std::make_unique<RunWriter>(out.h5_path);
    writer_ptr->writeStatic({opt.resolved_scene_toml, opt.scene_source, scene.preset}, setup, scene);
  }
  RunWriter& writer = *writer_ptr;

  const long sample_steps = stepsPer(scene.output.force_sample_interval_us * 1e-6, dt);
  const long frame_steps = stepsPer(scene.output.frame_interval_us * 1e-6, dt);
  const long checkpoint_steps = scene.output.checkpoint_interval_us > 0
                                    ? stepsPer(scene.output.checkpoint_interval_us * 1e-6, dt)
                                    : 0;
  const double checkpoint_wall_s = scene.output.checkpoint_interval_wall_s;
  const double per_mm = 1e-3 / g.thickness;
  ForceSeries series;
  SampleAccumulator acc;
  double last_F_c = 0, last_F_t = 0, balance_error = 0;
  double wall_before = 0;  // wall time of the earlier processes of a resumed run
  if (opt.resume) {
    series.cut_length_mm = std::move(loop.series_cut_length_mm);
    series.F_c = std::move(loop.series_F_c);
    series.F_t = std::move(loop.series_F_t);
    acc.F_c = loop.acc_F_c;
    acc.F_t = loop.acc_F_t;
    acc.steps = loop.acc_steps;
    last_F_c = loop.last_F_c;
    last_F_t = loop.last_F_t;
    balance_error = loop.balance_error;
    wall_before = loop.wall_s;
  }
  RunSummary& sum = out.summary;
  ProgressLine progress(opt.show_progress);
  auto wallSince = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  auto last_checkpoint_wall = wall_start;

  auto checkpoint = [&] {
    writer.flush();  // run.h5 holds every sample and frame the checkpoint counts
    RunLoopState l;
    l.acc_F_c = acc.F_c;
    l.acc_F_t = acc.F_t;
    l.acc_steps = acc.steps;
    l.last_F_c = last_F_c;
    l.last_F_t = last_F_t;
    l.balance_error = balance_error;
    l.series_cut_length_mm = series.cut_length_mm;
    l.series_F_c = series.F_c;
    l.series_F_t = series.F_t;
    l.frames = writer.frames();
    l.samples = writer.samples();
    l.frame_times = writer.frameTimes();
    l.wall_s = wall_before + wallSince(wall_start);
    writeCheckpoint(checkpoint_path, header, w, sim.saveState(), l);
    last_checkpoint_wall = std::chrono::steady_clock::now();
  };
  auto frame = [&] {
    writer.writeFrame(w, sim.time(), sim.steps(), cutLengthAt(w.tool.position.x()), last_F_c, last_F_t);
  };
  // check: stop on the energy balance (not for the partial sample after a stop, which only
  // records).
  auto sample = [&](bool check) {
    last_F_c = acc.F_c / acc.steps / g.thickness * 1e-3;
    last_F_t = acc.F_t / acc.steps / g.thickness * 1e-3;
    acc = {};
    const double cut_mm = cutLengthAt(w.tool.position.x()) * 1e3;
    const EnergySnapshot e = sim.energy();
    balance_error = e.balanceError(0.0);
    series.cut_length_mm.push_back(cut_mm);
    series.F_c.push_back(last_F_c);
    series.F_t.push_back(last_F_t);
    writer.addSample({sim.time(), cut_mm, last_F_c, last_F_t, w.tool.position, e, balance_error});
    if (!check) return;
    // The balance is meaningful once the tool has done work on the specimen.
    const bool engaged = cut_mm * 1e-3 > 2 * g.disc_diameter && e.tool_work * per_mm > 0;
    if (engaged && balance_error > scene.numerics.max_energy_balance_error) {
      std::ostringstream s;
      s << "energy balance error " << balance_error << " exceeds numerics.max_energy_balance_error = "
        << scene.numerics.max_energy_balance_error << " (tool work " << e.tool_work * per_mm
        << " J/mm, stored " << e.stored() * per_mm << ", dissipated " << e.dissipated() * per_mm
        << ")";
      throw SimulationError(sim.steps(), -1, s.str());
    }
  };

  if (!opt.resume) frame();
  if (opt.steps_begin) opt.steps_begin();
  try {
    const auto stopWanted = [&] {
      return (opt.stop_requested && opt.stop_requested->load(std::memory_order_relaxed)) ||
             (opt.stop_after_steps > 0 && sim.steps() >= opt.stop_after_steps);
    };
    // After each step, on one thread of the step's team (Simulation::advance); false ends the
    // team's steps: a stop, or the tuner's new team size.
    const auto afterStep = [&] {
      const long k = sim.steps() - 1;  // the step just done
      if (tune_threads) tuner.stepDone(wallSince(wall_start));
      acc.add(w.tool.force_on_tool);
      if (sim.steps() % sample_steps == 0) sample(true);
      if (sim.steps() % frame_steps == 0) frame();
      if (sim.steps() < setup.total_steps &&
          ((checkpoint_steps > 0 && sim.steps() % checkpoint_steps == 0) ||
           (checkpoint_wall_s > 0 && (k & 255) == 0 &&
            wallSince(last_checkpoint_wall) >= checkpoint_wall_s)))
        checkpoint();
      if ((k & 255) == 0) {
        std::ostringstream s;
        s.precision(3);
        s << "step " << sim.steps() << "/" << setup.total_steps << "  t = " << sim.time() * 1e6
          << " us  cut = " << cutLengthAt(w.tool.position.x()) * 1e3 << " mm  F_c = " << last_F_c
          << " N/mm";
        progress.update(double(k) / setup.total_steps, s.str());
      }
      return !stopWanted() && !(tune_threads && tuner.threads() != team);
    };
    while (sim.steps() < setup.total_steps) {
      if (stopWanted()) {
        checkpoint();
        sum.status = RunStatus::Interrupted;
        sum.message = "interrupted at step " + std::to_string(sim.steps()) +
                      "; continue with chipdem run --resume " + opt.out_dir;
        break;
      }
      if (tune_threads && tuner.threads() != team) omp_set_num_threads(team = tuner.threads());
      sim.advance(setup.total_steps - sim.steps(), afterStep);
    }
    if (sum.status == RunStatus::Completed) sim.applyOutflowBoundary();  // those crossed since the last list build
    if (sum.status == RunStatus::Completed && sim.steps() % frame_steps != 0) frame();
    if (sum.status == RunStatus::Completed && acc.steps > 0) sample(true);
  } catch (const SimulationError& e) {
    sum.status = RunStatus::Failed;
    sum.message = e.what();
  }
  progress.finish();
  if (acc.steps > 0) sample(false);

  const double wall = wall_before + wallSince(wall_start);
  const SeriesStats fc = steadyStats(series.cut_length_mm, series.F_c,
                                     g.steady_state_from_cut * 1e3, g.cut_length * 1e3);
  const SeriesStats ft = steadyStats(series.cut_length_mm, series.F_t,
                                     g.steady_state_from_cut * 1e3, g.cut_length * 1e3);
  sum.mean_F_c_N_per_mm = fc.mean;
  sum.std_F_c_N_per_mm = fc.std_dev;
  sum.mean_F_t_N_per_mm = ft.mean;
  sum.std_F_t_N_per_mm = ft.std_dev;
  sum.steady_samples = fc.samples;
  countBroken(w.bonds, 2 * scene.cut.depth_of_cut_mm * 1e-3, sum);
  const FractureAccount& fracture = sim.fracture();
  sum.fracture_mode_I_J_per_mm = fracture.mode_I * per_mm;
  sum.fracture_mode_II_J_per_mm = fracture.mode_II * per_mm;
  sum.fracture_crushing_J_per_mm = fracture.crushing * per_mm;
  sum.fracture_released_J_per_mm = fracture.released * per_mm;
  sum.boundary_absorbed_J_per_mm = sim.energy().boundary_absorbed * per_mm;
  sum.particles = static_cast<long>(w.particles.size());
  sum.bonds = static_cast<long>(w.bonds.size());
  sum.steps = sim.steps();
  sum.active_particle_steps = sim.activeParticleSteps();
  sum.time_step_s = dt;
  sum.simulated_time_s = sim.time();
  sum.wall_time_s = wall;
  sum.particle_steps_per_s = wall > 0 ? double(sum.particles) * sum.steps / wall : 0;
  sum.energy_balance_error = balance_error;
  sum.max_threads = max_threads;
  sum.all_threads_step_share = tune_threads ? tuner.allThreadsShare() : (max_threads > 1 ? 1.0 : 0.0);
  if (tune_threads) omp_set_num_threads(max_threads);  // as the caller had it
  sum.mass_scaling_factor = scene.numerics.mass_scaling_factor;
  sum.chip_particles = chipParticles(w, g.workpiece_height);
  const OutflowAccount& outflow = sim.outflow();
  sum.discs_outflow = outflow.discs;
  sum.outflow_mass_kg_per_mm = outflow.mass * per_mm;
  sum.outflow_momentum_N_s_per_mm = {outflow.momentum_x * per_mm, outflow.momentum_y * per_mm};
  sum.outflow_energy_J_per_mm = outflow.energy * per_mm;
  sum.fastest_outflow_m_per_s = outflow.fastest_speed;
  sum.outflow_speed_bound_m_per_s = setup.params.outflow.speed_bound;
  if (sum.status == RunStatus::Completed && outflow.discs > 0)
    sum.message = outflowMessage(sum, outflow);
  sum.frames = writer.frames();
  if (sum.status == RunStatus::Completed && fc.samples == 0 && sum.message.empty())
    sum.message = "no force sample in the steady part of the cut";

  out.phase_times = sim.phaseTimes();
  writer.writeBonds(w.bonds);
  writer.writeContour(w.tool.contour, sim.time(), g.thickness);
  writer.writeSummary(sum);
  writeXdmf(out.xdmf_path, "run.h5", sum.particles, writer.frameTimes());
  writer_ptr.reset();  // run.h5 closed before the checkpoint goes
  if (sum.status == RunStatus::Completed) {
    std::error_code ec;  // nothing is left to resume
    fs::remove(checkpoint_path, ec);
  }
  return out;
}

}  // namespace chipdem
