// Sleeping far-field particles (engine/integrator/sleep.h): a resting lattice falls asleep and stays
// exactly at rest; an impact wave wakes the discs ahead of it before it arrives and moves them
// as the run without sleep does; the energy balance still closes; a cut keeps its forces; a
// resumed run with sleeping discs is bit-identical.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/io/run_reader.h"
#include "engine/run/cutting_run.h"
#include "engine/cutting/cutting_setup.h"
#include "engine/team/parallel.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

// A free bonded bar of the default material along the fibres, 0.5 mm x 0.07 mm, no tool.
struct Bar {
  World world;
  SimulationParams params;
};

Bar makeBar(bool sleep, double height = 0.07e-3) {
  omp_set_num_threads(1);  // 705 discs: one thread is faster (engine/run/cutting_run.cpp)
  const SceneSpec scene = loadScene(SceneSources{});
  Bar bar;
  World& w = bar.world;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  w.thickness = d;
  LatticeSpec l;
  l.disc_diameter = d;
  l.width = 0.5e-3;
  l.height = height;
  l.fibre_density = scene.specimen.fibre_density_kg_per_m3;
  l.matrix_density = scene.specimen.matrix_density_kg_per_m3;
  l.thickness = d;
  buildLattice(l, w);
  applyMaterial(scene, w);
  for (std::size_t i = 0; i < w.particles.size(); ++i) w.particles.setClamped(i, false);
  bar.params.time_step = 0.5 * criticalTimeStep(w).time_step;
  bar.params.skin = 0.3 * d;
  bar.params.sleep.enabled = sleep;
  bar.params.sleep.speed_threshold = scene.numerics.sleep_speed_threshold_m_per_s;
  bar.params.sleep.wake_distance = scene.numerics.sleep_wake_distance_um * 1e-6;
  return bar;
}

double speedOf(const ParticleArrays& p, std::size_t i) {
  return std::max(std::hypot(p.vx[i], p.vy[i]), std::abs(p.omega[i]) * p.radius[i]);
}

TEST(Sleep, RestingLatticeFallsAsleepAndStaysExactlyAtRest) {
  Bar bar = makeBar(true);
  const auto x0 = bar.world.particles.x, y0 = bar.world.particles.y;
  Simulation sim(bar.world, bar.params);
  for (int s = 0; s < 200; ++s) sim.step();
  const ParticleArrays& p = bar.world.particles;
  EXPECT_EQ(std::count(p.asleep.begin(), p.asleep.end(), 1), static_cast<long>(p.size()));
  EXPECT_EQ(p.x, x0);
  EXPECT_EQ(p.y, y0);
  EXPECT_EQ(sim.energy().kinetic, 0.0);
  EXPECT_EQ(sim.activeParticleSteps(), 0) << "the first activity pass runs before the first step";
}

// The left end is pushed along the bar from t = 0; the compression wave runs to the right.
void loadLeftEnd(World& w, double force) {
  ParticleArrays& p = w.particles;
  const double d = 2 * p.radius[0];
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i] < 0.8 * d) p.setExternalLoad(static_cast<std::int32_t>(i), force, 0);
}

// Sleep changes the team from step to step (a team only from kParallelMinParticles awake
// discs): a step on one thread after steps on two must not see their per-thread bond lists.
TEST(Sleep, FewerThreadsThanTheLastStepGiveTheSameResult) {
  Bar a = makeBar(false, 0.12e-3), b = makeBar(false, 0.12e-3);
  ASSERT_GE(a.world.particles.size(), static_cast<std::size_t>(kParallelMinParticles));
  loadLeftEnd(a.world, 1e-3);
  loadLeftEnd(b.world, 1e-3);
  Simulation one(a.world, a.params), mixed(b.world, b.params);
  for (int s = 0; s < 40; ++s) {
    omp_set_num_threads(1);
    one.step();
    omp_set_num_threads((s / 5) % 2 == 0 ? 2 : 1);  // back and forth, as the thread tuner goes
    mixed.step();
  }
  omp_set_num_threads(1);
  EXPECT_EQ(a.world.particles.x, b.world.particles.x);
  EXPECT_EQ(a.world.particles.vx, b.world.particles.vx);
  EXPECT_EQ(a.world.particles.omega, b.world.particles.omega);
}

// The team's split of the bonds, discs and pairs follows the threads' measured times
// (engine/team/force_balancer.h), so on three threads of a two-core machine it moves from step
// to step; any split must give one thread's sums.
TEST(Sleep, ThreeThreadsWithAMovingSplitGiveTheOneThreadResult) {
  Bar a = makeBar(false, 0.12e-3), b = makeBar(false, 0.12e-3);
  ASSERT_GE(a.world.particles.size(), static_cast<std::size_t>(kParallelMinParticles));
  loadLeftEnd(a.world, 1e-3);
  loadLeftEnd(b.world, 1e-3);
  omp_set_num_threads(1);
  Simulation one(a.world, a.params);
  for (int s = 0; s < 60; ++s) one.step();
  omp_set_num_threads(3);
  Simulation three(b.world, b.params);
  for (int s = 0; s < 60; ++s) three.step();
  omp_set_num_threads(1);
  EXPECT_EQ(a.world.particles.x, b.world.particles.x);
  EXPECT_EQ(a.world.particles.vx, b.world.particles.vx);
  EXPECT_EQ(a.world.particles.omega, b.world.particles.omega);
  EXPECT_EQ(a.world.particles.damping_dissipated, b.world.particles.damping_dissipated);
}

TEST(Sleep, ImpactWaveWakesDiscsBeforeItArrivesAndMovesThemAsWithoutSleep) {
  Bar off = makeBar(false), on = makeBar(true);
  // 1 mN per end disc: about 20 MPa of compression, a particle velocity near 1 m/s, 100 x
  // the speed threshold, and no bond fails.
  loadLeftEnd(off.world, 1e-3);
  loadLeftEnd(on.world, 1e-3);
  const auto x0 = off.world.particles.x, y0 = off.world.particles.y;
  Simulation a(off.world, off.params), b(on.world, on.params);
  const double v_th = on.params.sleep.speed_threshold;
  const ParticleArrays& pa = off.world.particles;
  const ParticleArrays& pb = on.world.particles;
  long asleep_at_start = 0, late_wakes = 0;
  // 250 steps: the woken zone crosses about two thirds of the bar.
  for (int s = 0; s < 250; ++s) {
    a.step();
    b.step();
    if (s == 0) asleep_at_start = std::count(pb.asleep.begin(), pb.asleep.end(), 1);
    for (std::size_t i = 0; i < pa.size(); ++i)
      if (speedOf(pa, i) > v_th && pb.asleep[i]) ++late_wakes;
  }
  EXPECT_GT(asleep_at_start, static_cast<long>(pa.size()) / 2) << "the far end should sleep at first";
  EXPECT_EQ(late_wakes, 0) << "a disc moving faster than the threshold without sleep was asleep";
  EXPECT_GT(std::count(pb.asleep.begin(), pb.asleep.end(), 1), 0) << "the wave has not crossed the bar";
  double max_u = 0, max_diff = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    max_u = std::max(max_u, std::hypot(pa.x[i] - x0[i], pa.y[i] - y0[i]));
    max_diff = std::max(max_diff, std::hypot(pb.x[i] - pa.x[i], pb.y[i] - pa.y[i]));
  }
  ASSERT_GT(max_u, 0);
  // What sleep drops is motion below the threshold ahead of the front: 1 % of the peak.
  EXPECT_LT(max_diff, 1e-2 * max_u) << "max displacement " << max_u << " m";
  // The energy balance (work of the load = stored + dissipated) closes as well as without sleep.
  const double err_off = a.energy().balanceError(0.0), err_on = b.energy().balanceError(0.0);
  EXPECT_LT(err_on, err_off + 1e-3) << "without sleep " << err_off;
  EXPECT_LT(b.activeParticleSteps(), a.activeParticleSteps());
}

fs::path outDir(const std::string& name) {
  const fs::path dir = fs::path(CHIPDEM_BINARY_DIR) / "test_output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SceneSpec previewCut(bool sleep, const std::string& extra = "", double cut_mm = 0.1) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=" + std::to_string(cut_mm), std::string("numerics.sleep_far_field=") + (sleep ? "true" : "false")};
  if (!extra.empty()) src.overrides.push_back(extra);
  return loadScene(src);
}

RunOutcome runIn(const SceneSpec& scene, const std::string& name, long stop_after = 0, bool resume = false) {
  RunOptions opt;
  opt.out_dir = resume ? (fs::path(CHIPDEM_BINARY_DIR) / "test_output" / name).string() : outDir(name).string();
  opt.resolved_scene_toml = printScene(scene);
  opt.stop_after_steps = stop_after;
  opt.resume = resume;
  return runCut(scene, opt);
}

TEST(Sleep, CutKeepsItsForcesAndSavesParticleSteps) {
  const RunOutcome off = runIn(previewCut(false), "sleep_cut_off");
  const RunOutcome on = runIn(previewCut(true), "sleep_cut_on");
  ASSERT_EQ(off.summary.status, RunStatus::Completed) << off.summary.message;
  ASSERT_EQ(on.summary.status, RunStatus::Completed) << on.summary.message;
  // Without sleep every disc is integrated at every step until it leaves through the outflow
  // boundary (engine/integrator/outflow.h).
  EXPECT_LE(off.summary.active_particle_steps, off.summary.particles * off.summary.steps);
  EXPECT_GE(off.summary.active_particle_steps,
            (off.summary.particles - off.summary.discs_outflow) * off.summary.steps);
  EXPECT_LT(on.summary.active_particle_steps, 0.97 * on.summary.particles * on.summary.steps)
      << "sleep saved under 3 % of the particle-steps: the test proves little";
  // The coarse preview cut is chaotic (F_c fluctuates by several times its mean, and a
  // 1e-4 change of the time step moves the mean by 8 %): the two means must agree within
  // three standard errors of a difference of two means of independent samples. Correlated
  // samples make the true error larger, so the bound is strict rather than lax. A sleeping
  // disc at the tool or in the chip would change F_c by far more.
  const auto& a = off.summary;
  const auto& b = on.summary;
  ASSERT_GT(a.steady_samples, 20);
  const double se = std::sqrt((a.std_F_c_N_per_mm * a.std_F_c_N_per_mm + b.std_F_c_N_per_mm * b.std_F_c_N_per_mm) /
                              a.steady_samples);
  EXPECT_NEAR(b.mean_F_c_N_per_mm, a.mean_F_c_N_per_mm, 3 * se);
  EXPECT_GT(b.mean_F_c_N_per_mm, 0.0);
  // The kinetic energy of discs put to sleep is booked as damping: the balance closes as well.
  EXPECT_LT(b.energy_balance_error, a.energy_balance_error + 1e-3);
}

TEST(Sleep, TwoThreadsAndResumeAreBitIdentical) {
  const SceneSpec one = previewCut(true, "numerics.threads=1", 0.05);
  const SceneSpec two = previewCut(true, "numerics.threads=2", 0.05);
  const RunOutcome a = runIn(one, "sleep_threads_1");
  const RunOutcome b = runIn(two, "sleep_threads_2");
  const long half = a.summary.steps / 2 + 7;
  const RunOutcome stopped = runIn(one, "sleep_resumed", half);
  ASSERT_EQ(stopped.summary.status, RunStatus::Interrupted) << stopped.summary.message;
  const RunOutcome resumed = runIn(one, "sleep_resumed", 0, true);
  ASSERT_EQ(resumed.summary.status, RunStatus::Completed) << resumed.summary.message;
  io::RunReader ra(a.h5_path), rb(b.h5_path), rc(resumed.h5_path);
  const auto last = ra.frameCount() - 1;
  EXPECT_EQ(ra.readFrame(last).position_m, rb.readFrame(last).position_m);
  EXPECT_EQ(ra.readFrame(last).position_m, rc.readFrame(last).position_m);
  EXPECT_EQ(ra.readForces().F_c_N_per_mm, rb.readForces().F_c_N_per_mm);
  EXPECT_EQ(ra.readForces().F_c_N_per_mm, rc.readForces().F_c_N_per_mm);
  EXPECT_EQ(a.summary.active_particle_steps, resumed.summary.active_particle_steps);
  EXPECT_LT(a.summary.active_particle_steps, a.summary.particles * a.summary.steps) << "nothing slept";
}

}  // namespace
}  // namespace chipdem
