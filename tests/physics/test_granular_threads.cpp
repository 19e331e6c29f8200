// A granular packing (no bonds): the contact phase adds each contact straight into its discs'
// sums where the thread owns the disc and defers the rest to the gather
// (engine/integrator/contact_phase.cpp). The result must not depend on the team: positions,
// velocities and every disc's dissipation accounts bit for bit on 1, 2 and 3 threads. And the
// accounts must close: what the contacts dissipate is what the discs lose. Simulation::advance
// (one team for many steps) must give the step-by-step result, stop where after_step says,
// and pass on a step's failure. A tool pushed into the packing's side touches discs of every
// row, so its candidates fall to every thread (engine/integrator/tool_phase.cpp): the discs and the
// tool's force, contour and work must still be those of one thread.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/integrator/diagnostics.h"
#include "engine/team/parallel.h"
#include "engine/integrator/simulation.h"
#include "tests/physics/granular_packing.h"

namespace chipdem {
namespace {

constexpr double kRadius = kPackingRadius, kThickness = kPackingThickness, kDensity = kPackingDensity;

struct PackingRun {
  World world = granularPacking();
  EnergySnapshot initial, final;
};

void runOn(int threads, int steps, PackingRun& r, double time_step = 2e-7) {
  omp_set_num_threads(threads);
  Simulation sim(r.world, packingParams(time_step));
  r.initial = sim.energy();
  for (int s = 0; s < steps; ++s) sim.step();
  r.final = sim.energy();
  omp_set_num_threads(omp_get_num_procs());
}

void expectSameDiscs(const World& a, const World& b) {
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.vy, b.particles.vy);
  EXPECT_EQ(a.particles.omega, b.particles.omega);
  EXPECT_EQ(a.particles.fx, b.particles.fx);
  EXPECT_EQ(a.particles.damping_dissipated, b.particles.damping_dissipated);
  EXPECT_EQ(a.particles.friction_dissipated, b.particles.friction_dissipated);
}

// (stored + dissipated - initial stored) / dissipated at the end.
double balanceMiss(const PackingRun& r) {
  return (r.final.stored() + r.final.dissipated() - r.initial.stored()) / r.final.dissipated();
}

TEST(GranularThreads, OneTwoAndThreeThreadsGiveBitIdenticalDiscsAndAccounts) {
  PackingRun one, two, three;
  runOn(1, 150, one);
  runOn(2, 150, two);
  runOn(3, 150, three);
  for (const PackingRun* r : {&two, &three}) {
    const ParticleArrays &a = one.world.particles, &b = r->world.particles;
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.vy, b.vy);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(a.fx, b.fx);
    EXPECT_EQ(a.torque, b.torque);
    EXPECT_EQ(a.damping_dissipated, b.damping_dissipated);
    EXPECT_EQ(a.friction_dissipated, b.friction_dissipated);
  }
  EXPECT_GT(one.final.damping_dissipated, 0);
  EXPECT_GT(one.final.friction_dissipated, 0);
}

// The packing with rows 40 .. rows-1 on top, at rest and just apart (their pairs are listed,
// none touches): they fall asleep while the 40 rows below stay awake.
World packingWithRestingTop(int rows) {
  World w = granularPacking();
  const double a = 2 * kRadius * 0.999, row = a * std::sqrt(3.0) / 2, apart = 2 * kRadius * 1.001;
  for (int r = 40; r < rows; ++r)
    for (int c = 0; c < 40; ++c)
      w.particles.add((c + 0.5 * (r % 2)) * apart, 39 * row + (r - 39) * apart, kRadius, kDensity, kThickness,
                      ParticleKind::Fibre);
  w.finaliseBonds();
  return w;
}

// With part of the packing asleep, a team's contact-list rebuild splits all discs, not the
// awake ones, between its threads (engine/integrator/pair_rebuild.cpp): the list, and so every disc,
// must be one thread's. A small skin rebuilds the list every few steps.
TEST(GranularThreads, TeamRebuildsWithSleepingDiscsGiveTheOneThreadResult) {
  World a = packingWithRestingTop(60), b = a;
  SimulationParams params = packingParams(2e-7);
  params.skin = 3e-6;
  params.sleep.enabled = true;
  params.sleep.speed_threshold = 1e-3;
  params.sleep.wake_distance = 6 * kRadius;  // at least two interaction ranges (sleep.h)
  omp_set_num_threads(1);
  Simulation one(a, params);
  omp_set_num_threads(2);
  Simulation two(b, params);
  const long n = static_cast<long>(a.particles.size());
  long team_steps_with_sleepers = 0;
  for (int s = 0; s < 200; ++s) {
    omp_set_num_threads(1);
    one.step();
    omp_set_num_threads(2);
    const long awake_before = two.activeParticleSteps();
    two.step();
    const long awake = two.activeParticleSteps() - awake_before;
    if (awake >= kParallelMinParticles && awake < n) ++team_steps_with_sleepers;
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(team_steps_with_sleepers, 100) << "steps run by a team with some discs asleep";
  EXPECT_GT(two.neighbourListBuilds(), 5);
  EXPECT_EQ(one.neighbourListBuilds(), two.neighbourListBuilds());
  expectSameDiscs(a, b);
  EXPECT_EQ(a.particles.asleep, b.particles.asleep);
}

TEST(GranularThreads, TheDissipatedEnergyIsWhatTheDiscsLose) {
  // No work is done on the packing: stored + dissipated stays the initial stored energy up to
  // the integrator's error, which is first order in dt / t_contact (the dashpot's power is
  // booked at the half-step velocities): halving the step halves the miss. A contact end that
  // did not book its share would miss by a fixed part of the dissipated energy, at any step.
  PackingRun coarse, fine;
  runOn(1, 400, coarse);
  runOn(1, 800, fine, 1e-7);
  ASSERT_GT(coarse.final.dissipated(), 0.25 * coarse.initial.stored());  // a good part of it
  EXPECT_LT(std::abs(balanceMiss(coarse)), 2.0 / 40);  // twice dt / t_contact
  EXPECT_NEAR(balanceMiss(fine) / balanceMiss(coarse), 0.5, 0.15);
}

// The packing with a tool whose rake face (vertical, taller than the packing's 40 rows of
// 1.73 radii) stands a tenth of a radius into the left column, moving into it at 1 m/s.
World packingWithTool() {
  World w = granularPacking();
  ToolGeometry g;
  g.clearance_angle_rad = 10 * M_PI / 180;
  g.edge_radius = 0.1 * kRadius;
  g.rake_face_length = 80 * kRadius;
  g.flank_face_length = 10 * kRadius;
  ToolState& tool = w.tool;
  tool.shape.emplace(g);
  tool.contact = w.particle_contact;
  double left = 1e300;
  for (std::size_t k = 0; k < w.particles.size(); ++k) left = std::min(left, w.particles.x[k] - kRadius);
  tool.position = Vec2(left - g.edge_radius + 0.1 * kRadius, -2 * kRadius);
  tool.velocity = Vec2(1.0, 0);
  tool.spring.assign(w.particles.size(), 0.0);
  tool.contour.reset(tool.shape->flankEnd(), tool.shape->rakeEnd(), kRadius);
  return w;
}

struct ToolRun {
  World world = packingWithTool();
  EnergySnapshot energy;
};

void runToolOn(int threads, ToolRun& r) {
  omp_set_num_threads(threads);
  Simulation sim(r.world, packingParams(2e-7));
  sim.advance(300, [] { return true; });
  r.energy = sim.energy();
  omp_set_num_threads(omp_get_num_procs());
}

TEST(GranularThreads, AToolAcrossEveryThreadsDiscsGivesTheOneThreadResult) {
  ToolRun one;
  runToolOn(1, one);
  const std::vector<std::int32_t>& cand = one.world.tool.candidates;
  const auto n = static_cast<std::int32_t>(one.world.particles.size());
  ASSERT_FALSE(cand.empty());
  ASSERT_LT(cand.front(), n / 4) << "the candidates must reach every thread's discs";
  ASSERT_GT(cand.back(), 3 * n / 4);
  ASSERT_GT(one.energy.tool_work, 0) << "the tool did not push";
  for (int threads : {2, 3}) {
    ToolRun r;
    runToolOn(threads, r);
    const World &a = one.world, &b = r.world;
    EXPECT_EQ(a.particles.x, b.particles.x) << threads << " threads";
    EXPECT_EQ(a.particles.vy, b.particles.vy);
    EXPECT_EQ(a.particles.omega, b.particles.omega);
    EXPECT_EQ(a.tool.spring, b.tool.spring);
    EXPECT_EQ(a.tool.force_on_tool.x(), b.tool.force_on_tool.x());
    EXPECT_EQ(a.tool.force_on_tool.y(), b.tool.force_on_tool.y());
    EXPECT_EQ(a.tool.contour.normal_impulse, b.tool.contour.normal_impulse);
    EXPECT_EQ(a.tool.contour.friction_work, b.tool.contour.friction_work);
    EXPECT_EQ(one.energy.tool_work, r.energy.tool_work);
    EXPECT_EQ(one.energy.friction_dissipated, r.energy.friction_dissipated);
    EXPECT_EQ(one.energy.damping_dissipated, r.energy.damping_dissipated);
  }
}

TEST(GranularThreads, AdvanceOnOneTeamGivesTheStepByStepResult) {
  PackingRun one;
  runOn(1, 150, one);
  for (int threads : {2, 3}) {
    omp_set_num_threads(threads);
    World w = granularPacking();
    Simulation sim(w, packingParams(2e-7));
    long calls = 0;
    sim.advance(150, [&] { return ++calls > 0; });
    omp_set_num_threads(omp_get_num_procs());
    EXPECT_EQ(calls, 150) << threads << " threads";
    EXPECT_EQ(sim.steps(), 150);
    expectSameDiscs(one.world, w);
  }
}

TEST(GranularThreads, AdvanceStopsAfterTheStepWhoseCallReturnsFalse) {
  PackingRun stepped;
  runOn(1, 37, stepped);
  omp_set_num_threads(2);
  World w = granularPacking();
  Simulation sim(w, packingParams(2e-7));
  sim.advance(150, [&] { return sim.steps() < 37; });
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(sim.steps(), 37);
  expectSameDiscs(stepped.world, w);
}

TEST(GranularThreads, AdvancePassesOnTheFailureOfAStepOrOfItsCall) {
  omp_set_num_threads(2);
  {
    World w = granularPacking();
    Simulation sim(w, packingParams(2e-7));
    EXPECT_THROW(sim.advance(150, [&] {
      if (sim.steps() == 20) throw std::runtime_error("from after_step");
      return true;
    }), std::runtime_error);
    EXPECT_EQ(sim.steps(), 20);
  }
  // A step far above the contacts' stability limit: the overlap check stops the run at the
  // same step as step() does.
  long failed_at[2] = {-1, -1};
  for (int use_advance : {0, 1}) {
    World w = granularPacking();
    Simulation sim(w, packingParams(2e-4));
    try {
      if (use_advance) sim.advance(1000, [] { return true; });
      else
        for (int s = 0; s < 1000; ++s) sim.step();
    } catch (const SimulationError& e) {
      failed_at[use_advance] = e.step();
    }
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GE(failed_at[0], 0) << "the unstable packing did not fail";
  EXPECT_EQ(failed_at[0], failed_at[1]);
}

}  // namespace
}  // namespace chipdem
