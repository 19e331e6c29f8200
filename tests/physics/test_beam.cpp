// One fibre chain as a cantilever (tip deflection P L^3 / 3EI, stretch P L / EA) and bond
// failure exactly at the strength, in tension and in shear.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/beam_bond.h"
#include "engine/laws/bond_softening.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = kFibreDisc, kDensity = kFibreDensity;

World chain(int discs, const BeamSection& s) {
  World w;
  w.thickness = kD;
  for (int k = 0; k < discs; ++k)
    w.particles.add(k * kD, 0, 0.5 * kD, kDensity, kD, ParticleKind::Fibre);
  for (int k = 0; k + 1 < discs; ++k) w.bonds.add(k, k + 1, BondType::Fibre, kD, 1, 0);
  w.bonds.sections[0] = s;
  w.particles.setClamped(0, true);
  w.finaliseBonds();
  return w;
}

// Damped to rest under a tip load; returns the tip displacement.
Vec2 staticTip(World& w, Vec2 load) {
  const int tip = static_cast<int>(w.particles.size()) - 1;
  w.particles.setExternalLoad(tip, load.x(), load.y());
  const BeamSection& s = w.bonds.sections[0];
  const double L = tip * kD, m_lin = w.particles.mass[0] / kD;
  const double omega1 = 3.516 * std::sqrt(s.youngs_modulus * s.secondMoment() / (m_lin * std::pow(L, 4)));
  SimulationParams params;
  params.time_step = 0.5 * criticalTimeStep(w).time_step;
  params.global_damping = 2 * omega1;  // near-critical for the first bending mode
  params.skin = 0.1 * kD;
  Simulation sim(w, params);
  for (int k = 0; k < 60000; ++k) sim.step();
  return Vec2(w.particles.x[tip] - tip * kD, w.particles.y[tip]);
}

TEST(Cantilever, TipDeflectionMatchesEulerBernoulli) {
  const BeamSection s = fibreSection();
  World w = chain(11, s);
  const double L = 10 * kD, EI = s.youngs_modulus * s.secondMoment();
  const double P = 1e-4 * 3 * EI / (L * L);  // deflection 1e-4 L: geometrically linear
  const Vec2 tip = staticTip(w, Vec2(0, -P));
  const double expected = P * L * L * L / (3 * EI);
  // Hermite beam elements are exact at the nodes for end loads; tolerance 0.1 %.
  EXPECT_NEAR(-tip.y(), expected, 1e-3 * expected);
}

TEST(Cantilever, AxialStretchMatchesEA) {
  const BeamSection s = fibreSection();
  World w = chain(11, s);
  const double L = 10 * kD, EA = s.youngs_modulus * s.area();
  const double P = 1e-4 * EA;
  const Vec2 tip = staticTip(w, Vec2(P, 0));
  EXPECT_NEAR(tip.x(), P * L / EA, 1e-3 * P * L / EA);
}

TEST(BeamBond, EnergyGradientGivesForces) {
  // Forces are minus the gradient of the bond energy: check by central differences.
  const BeamSection s = fibreSection();
  BeamBondInput in{Vec2(kD * 1.001, 0.02 * kD), Vec2::Zero(), 0.01, -0.02, 0, 0, Vec2(1, 0), kD};
  const BeamBondResult r = evaluateBeamBond(in, s, 0);
  const double h = 1e-6 * kD;
  for (int axis = 0; axis < 2; ++axis) {
    BeamBondInput plus = in, minus = in;
    plus.rel_position[axis] += h;
    minus.rel_position[axis] -= h;
    const double grad = (evaluateBeamBond(plus, s, 0).energy - evaluateBeamBond(minus, s, 0).energy) / (2 * h);
    EXPECT_NEAR(r.force_on_j[axis], -grad, 1e-6 * r.force_on_j.norm());
  }
  BeamBondInput plus = in, minus = in;
  plus.theta_i += 1e-7;
  minus.theta_i -= 1e-7;
  const double grad = (evaluateBeamBond(plus, s, 0).energy - evaluateBeamBond(minus, s, 0).energy) / 2e-7;
  EXPECT_NEAR(r.torque_i, -grad, 1e-6 * std::abs(r.torque_i));
}

double breakTime(PrescribedPair& p, int max_steps) {
  Simulation sim(p.world, p.params);
  for (int k = 0; k < max_steps && !p.world.bonds.broken[0]; ++k) sim.step();
  return p.world.bonds.brokenTime(0);
}

TEST(BondFailure, TensionBreaksAtTheTensileStrength) {
  const BeamSection s = fibreSection();
  const double v = 1.0;
  PrescribedPair p = prescribed(s, Vec2(v, 0));
  const double expected = s.tensile_strength / s.youngs_modulus * kD / v;  // sigma = E dL / L0
  const double t = breakTime(p, 2000000);
  ASSERT_FALSE(std::isnan(t));
  EXPECT_GE(t, expected - 1e-3 * p.params.time_step);
  EXPECT_LE(t, expected + p.params.time_step * 1.001);
  EXPECT_EQ(p.world.bonds.failureMode(0), FailureMode::Tensile);
}

TEST(BondFailure, TransverseSlidingBreaksAtTheShearStrength) {
  BeamSection s = fibreSection();
  s.shear_strength = 0.2e9;  // below half the tensile: shear governs (tau = sigma_bending / 2)
  const double v = 1.0;
  PrescribedPair p = prescribed(s, Vec2(0, v));
  // Rotations held at 0: psi = -phi, tau = 1.5 * 12 E I phi / (L0^2 A).
  const double phi = s.shear_strength * kD * kD * s.area() / (18 * s.youngs_modulus * s.secondMoment());
  const double expected = kD * std::tan(phi) / v;
  const double t = breakTime(p, 2000000);
  ASSERT_FALSE(std::isnan(t));
  EXPECT_GE(t, expected - 1e-3 * p.params.time_step);
  EXPECT_LE(t, expected + p.params.time_step * 1.001);
  EXPECT_EQ(p.world.bonds.failureMode(0), FailureMode::Shear);
}

TEST(BondFailure, CompressionBreaksAtTheCompressiveStrength) {
  const BeamSection s = fibreSection();
  const double v = 1.0;
  PrescribedPair p = prescribed(s, Vec2(-v, 0));
  const double expected = s.compressive_strength / s.youngs_modulus * kD / v;  // -sigma = E |dL| / L0
  const double t = breakTime(p, 2000000);
  ASSERT_FALSE(std::isnan(t));
  EXPECT_GE(t, expected - 1e-3 * p.params.time_step);
  EXPECT_LE(t, expected + p.params.time_step * 1.001);
  EXPECT_EQ(p.world.bonds.failureMode(0), FailureMode::Compressive);
}

TEST(BondFailure, StressJustBelowStrengthHolds) {
  const BeamSection s = fibreSection();
  const double stretch = s.tensile_strength / s.youngs_modulus * kD;
  BeamBondInput in{Vec2(kD + stretch * (1 - 1e-9), 0), Vec2::Zero(), 0, 0, 0, 0, Vec2(1, 0), kD};
  EXPECT_LT(failureIndex(evaluateBeamBond(in, s, 0), s).value, 1.0);
  in.rel_position.x() = kD + stretch * (1 + 1e-9);
  const FailureIndex f = failureIndex(evaluateBeamBond(in, s, 0), s);
  EXPECT_GE(f.value, 1.0);
  EXPECT_EQ(f.mode, FailureMode::Tensile);
}

}  // namespace
}  // namespace chipdem
