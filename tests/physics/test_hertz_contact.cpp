// The hertz normal law (engine/laws/hertz_normal.h) against its analytic results: the
// force-overlap curve, its energy and tangent stiffness; through the contact loop with unequal
// discs and on the tool's face; an undamped head-on collision (energy conserved, the maximum
// overlap and contact time of the closed form); the coefficient of restitution against a
// finely integrated reference, the same at any impact speed; the critical time step at the
// largest allowed overlap; and a short cut with it end to end.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/contact_laws.h"
#include "engine/cutting/cutting_setup.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

constexpr double kRadius = 3.5e-6, kThickness = 7e-6, kDensity = 1760, kStiffness = 1e5;

ContactLawChoice hertz() { return contactLawChoice("hertz", "incremental-coulomb", "none"); }

ContactParams hertzParams(double alpha) {
  ContactParams p;
  p.normal_stiffness = kStiffness;
  p.tangential_stiffness = 0.5 * kStiffness;
  p.damping_ratio = alpha;
  return p;
}

// The closed form F = (4/3) K sqrt(delta / R*) delta, written out here.
double hertzForce(double overlap, double curvature) {
  return 4.0 / 3.0 * kStiffness * std::sqrt(overlap * curvature) * overlap;
}

TEST(HertzLaw, ForceGrowsAsTheOverlapToThePowerThreeHalves) {
  const ContactParams p = hertzParams(0);
  const double curvature = 2 / kRadius;
  for (double overlap : {1e-10, 1e-9, 3e-8, 5e-7}) {
    const NormalResult f = HertzNormal::evaluate({overlap, 0, 0, curvature}, p);
    EXPECT_NEAR(f.force, hertzForce(overlap, curvature), 1e-14 * f.force) << overlap;
    const NormalResult twice = HertzNormal::evaluate({2 * overlap, 0, 0, curvature}, p);
    EXPECT_NEAR(std::log2(twice.force / f.force), 1.5, 1e-12) << overlap;
    EXPECT_EQ(f.damping_power, 0);
  }
}

TEST(HertzLaw, EnergyIsTheForcesIntegralAndTheStiffnessItsSlope) {
  const ContactParams p = hertzParams(0);
  const double curvature = 1 / kRadius + 1 / (2 * kRadius), overlap = 2e-7;
  // Simpson's rule on F(delta) from 0: the integrand's sqrt at 0 limits it to about 1e-7.
  const int n = 20000;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * HertzNormal::evaluate({overlap * k / n, 0, 0, curvature}, p).force;
  }
  const double integral = sum * overlap / n / 3;
  EXPECT_NEAR(HertzNormal::energy(overlap, curvature, p), integral, 1e-6 * integral);
  // Central difference of the force: the tangent stiffness 2 K sqrt(delta / R*), to 1e-6.
  const double h = 1e-4 * overlap;
  const double slope = (HertzNormal::evaluate({overlap + h, 0, 0, curvature}, p).force -
                        HertzNormal::evaluate({overlap - h, 0, 0, curvature}, p).force) / (2 * h);
  EXPECT_NEAR(HertzNormal::stiffestTangent(p, overlap * curvature), slope, 1e-6 * slope);
}

TEST(HertzLaw, IsRegisteredByName) {
  EXPECT_EQ(lawPositionOf(NormalContactLaws{}, "hertz"), hertz().normal);
  EXPECT_GT(hertz().normal, 0);  // not the default
  EXPECT_THROW(contactLawChoice("jkr", "incremental-coulomb", "none"), std::invalid_argument);
}

// Two free discs of radii r0 and r1, the second moving at v toward the first.
World twoDiscs(double alpha, double v, double r1 = kRadius, double gap = 1e-8) {
  World w;
  w.thickness = kThickness;
  w.particles.add(0, 0, kRadius, kDensity, kThickness, ParticleKind::Fibre);
  w.particles.add(kRadius + r1 + gap, 0, r1, kDensity, kThickness, ParticleKind::Fibre);
  w.particles.vx[1] = -v;
  w.particle_contact = hertzParams(alpha);
  w.contact_law = hertz();
  w.finaliseBonds();
  return w;
}

double reducedMass(const World& w) {
  const double a = w.particles.mass[0], b = w.particles.mass[1];
  return a * b / (a + b);
}

TEST(HertzContact, TheContactLoopAndEnergyUseTheLawWithUnequalRadii) {
  const double r1 = 2 * kRadius, overlap = 1e-7;
  World w = twoDiscs(0.3, 0, r1, -overlap);  // at rest, overlapping
  SimulationParams params;
  params.time_step = 1e-12;
  params.skin = 0.2 * kRadius;
  Simulation sim(w, params);  // forces at t = 0
  const double curvature = 1 / kRadius + 1 / r1;
  const double expected = hertzForce(overlap, curvature);
  EXPECT_NEAR(w.particles.fx[1], expected, 1e-9 * expected);
  EXPECT_NEAR(w.particles.fx[0], -expected, 1e-9 * expected);
  const double energy = 8.0 / 15.0 * kStiffness * std::sqrt(overlap * curvature) * overlap * overlap;
  EXPECT_NEAR(sim.energy().contact, energy, 1e-8 * energy);
}

TEST(HertzContact, TheToolFaceIsFlat) {
  World w;
  w.thickness = kThickness;
  ToolGeometry g;
  g.rake_angle_rad = 0;
  g.clearance_angle_rad = 10 * M_PI / 180;
  g.edge_radius = 2e-6;
  g.rake_face_length = 2e-4;
  g.flank_face_length = 1e-4;
  w.tool.shape.emplace(g);
  w.tool.contact = hertzParams(0.3);
  w.contact_law = hertz();
  const double overlap = 1e-7;
  // On the rake face (its outward normal +x at rake 0), 50 um above the edge.
  w.particles.add(g.edge_radius + kRadius - overlap, g.edge_radius + 50e-6, kRadius, kDensity,
                  kThickness, ParticleKind::Fibre);
  w.finaliseBonds();
  SimulationParams params;
  params.time_step = 1e-12;
  params.skin = 0.2 * kRadius;
  Simulation sim(w, params);
  const double expected = hertzForce(overlap, 1 / kRadius);
  EXPECT_NEAR(w.particles.fx[0], expected, 1e-9 * expected);
  EXPECT_NEAR(w.particles.fy[0], 0, 1e-12 * expected);
}

// The largest overlap of an undamped impact at v0, from energy: (8/15) K sqrt(1/R*) delta^(5/2)
// = M v0^2 / 2; the contact lasts t_c = (4/5) B(2/5, 1/2) delta_max / v0.
struct UndampedImpact {
  double max_overlap, contact_time;
};
UndampedImpact undampedImpact(double reduced_mass, double curvature, double v0) {
  const double max_overlap =
      std::pow(15 * reduced_mass * v0 * v0 / (16 * kStiffness * std::sqrt(curvature)), 0.4);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return {max_overlap, 0.8 * beta * max_overlap / v0};
}

struct Collision {
  double restitution, contact_time, max_overlap, worst_energy_drift;
};

// Steps the head-on collision of twoDiscs at dt = t_c / 2000 until the force has returned to
// zero with the discs separating.
Collision collide(World& w, double v0) {
  const UndampedImpact a = undampedImpact(reducedMass(w), 2 / kRadius, v0);
  SimulationParams params;
  params.time_step = a.contact_time / 2000;
  params.skin = 0.2 * kRadius;
  Simulation sim(w, params);
  const ParticleArrays& q = w.particles;
  const double e0 = sim.energy().stored();
  Collision c{0, 0, 0, 0};
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 200000 && t_end < 0; ++k) {
    sim.step();
    const double overlap = 2 * kRadius - (q.x[1] - q.x[0]);
    if (overlap > 0 && t_start < 0) t_start = sim.time();
    c.max_overlap = std::max(c.max_overlap, overlap);
    c.worst_energy_drift = std::max(c.worst_energy_drift, std::abs(sim.energy().stored() - e0) / e0);
    if (t_start >= 0 && q.fx[1] == 0 && q.vx[1] - q.vx[0] > 0) t_end = sim.time();
  }
  c.restitution = (q.vx[1] - q.vx[0]) / v0;
  c.contact_time = t_end - t_start;
  return c;
}

TEST(HertzCollision, UndampedHeadOnImpactConservesEnergyAndMatchesTheClosedForm) {
  const double v0 = 1.0;
  World w = twoDiscs(0, v0);
  const UndampedImpact a = undampedImpact(reducedMass(w), 2 / kRadius, v0);
  const Collision c = collide(w, v0);
  // Velocity Verlet at dt = t_c / 2000: energy within 1e-6, the rebound speed within 1e-5,
  // the largest overlap and the contact time within 1e-3 (a step's share of t_c is 5e-4).
  EXPECT_LT(c.worst_energy_drift, 1e-6);
  EXPECT_NEAR(c.restitution, 1.0, 1e-5);
  EXPECT_NEAR(c.max_overlap, a.max_overlap, 1e-3 * a.max_overlap);
  EXPECT_NEAR(c.contact_time, a.contact_time, 1e-3 * a.contact_time);
}

// The restitution of m delta'' = -(4/3) K sqrt(delta/R*) delta - c0 (delta/R*)^(1/4) delta' in
// units where it reads u'' = -u^(3/2) - b u^(1/4) u', u(0) = 0, u'(0) = 1, with
// b = c0 / sqrt(k_h m) = 2 alpha sqrt(3/2) (k_h = (4/3) K sqrt(1/R*)): RK4 until the force
// returns to zero; -u' there is the restitution.
double referenceRestitution(double alpha, double dtau) {
  const double b = 2 * alpha * std::sqrt(1.5);
  const auto accel = [b](double u, double v) {
    const double up = std::max(u, 0.0);
    return -up * std::sqrt(up) - b * std::sqrt(std::sqrt(up)) * v;
  };
  double u = 0, v = 1;
  for (long k = 0; k < 100000000; ++k) {
    const double k1u = v, k1v = accel(u, v);
    const double k2u = v + 0.5 * dtau * k1v, k2v = accel(u + 0.5 * dtau * k1u, v + 0.5 * dtau * k1v);
    const double k3u = v + 0.5 * dtau * k2v, k3v = accel(u + 0.5 * dtau * k2u, v + 0.5 * dtau * k2v);
    const double k4u = v + dtau * k3v, k4v = accel(u + dtau * k3u, v + dtau * k3v);
    u += dtau / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    v += dtau / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v < 0 && (u <= 0 || accel(u, v) >= 0)) break;  // no longer pushing apart
  }
  return -v;
}

TEST(HertzCollision, ReferenceRestitutionHasConverged) {
  for (double alpha : {0.05, 0.3}) {
    EXPECT_NEAR(referenceRestitution(alpha, 1e-4), referenceRestitution(alpha, 2e-5), 1e-6) << alpha;
    EXPECT_LT(referenceRestitution(alpha, 1e-4), 1.0);
  }
  EXPECT_NEAR(referenceRestitution(0, 1e-4), 1.0, 1e-6);
}

class HertzRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HertzRestitution, MatchesTheIntegratedReferenceAtAnyImpactSpeed) {
  const double alpha = GetParam(), reference = referenceRestitution(alpha, 2e-5);
  for (double v0 : {0.1, 1.0, 10.0}) {
    World w = twoDiscs(alpha, v0);
    // dt = t_c / 2000: within 1e-3 of the reference at every speed over two decades (the
    // law's restitution does not depend on it; a dashpot constant in delta would make it).
    EXPECT_NEAR(collide(w, v0).restitution, reference, 1e-3 * reference) << "alpha " << alpha << " v0 " << v0;
  }
}
INSTANTIATE_TEST_SUITE_P(Alphas, HertzRestitution, ::testing::Values(0.05, 0.2, 0.5));

TEST(HertzTimeStep, CountsTheStiffnessAtTheLargestAllowedOverlap) {
  World w = twoDiscs(0, 0, kRadius, 1e-6);  // apart: only the bound's six contacts count
  const double m = w.particles.mass[1], f = 0.5;
  // Six contacts, each 2 (k_n + K_t) / m in the translation row; hertz: k_n = 2 K sqrt(2 f).
  const double hertz_row = 6 * 2 * (2 * kStiffness * std::sqrt(2 * f) + 0.5 * kStiffness) / m;
  EXPECT_NEAR(criticalTimeStep(w, 6, f).omega_max, std::sqrt(hertz_row), 1e-12 * std::sqrt(hertz_row));
  w.contact_law = ContactLawChoice{};
  const double linear_row = 6 * 2 * (kStiffness + 0.5 * kStiffness) / m;
  EXPECT_NEAR(criticalTimeStep(w, 6, f).omega_max, std::sqrt(linear_row), 1e-12 * std::sqrt(linear_row));
}

TEST(HertzCut, TheScenesLawReachesTheRunAndItsTimeStep) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"contacts.normal_law=hertz"};
  const CuttingSetup with_hertz = buildCuttingSetup(loadScene(src));
  src.overrides = {};
  const CuttingSetup linear = buildCuttingSetup(loadScene(src));
  EXPECT_EQ(with_hertz.world.contact_law.normal, hertz().normal);
  EXPECT_EQ(linear.world.contact_law.normal, 0);
  EXPECT_LE(with_hertz.critical.omega_max, criticalTimeStep(with_hertz.world, 6, 1.0).omega_max);
  EXPECT_GE(with_hertz.critical.omega_max, linear.critical.omega_max);
}

}  // namespace
}  // namespace chipdem
