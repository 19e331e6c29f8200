// The softening bond (bond_softening.h): on a proportional path in any mode it dissipates the
// Benzeggagh-Kenane energy times its section, to rounding; unloading and reloading follow the
// damaged secant and dissipate nothing; crushing softens with its own energy; a brittle bond
// releases what it stored at the strength.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/bond_softening.h"
#include "engine/world/bond_state.h"
#include "engine/integrator/simulation.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = kFibreDisc, kSpeed = 1.0, kStep = 1e-10;  // the fixture's step
constexpr double kTolerance = 1e-6;                              // the closed form, relative

// --- The law alone, on a proportional path: U0 = U1 lambda^2 -------------------------------

struct PathResult {
  double softening = 0, released = 0, damage = 0;
  bool ruptured = false;
};

// Index from `from` to `to` in `steps` equal increments, D carried along.
PathResult drive(double from, double to, int steps, double u1, double toughness_area, PathResult r) {
  for (int k = 1; k <= steps && !r.ruptured; ++k) {
    const double index = from + (to - from) * k / steps;
    const DamageGrowth g = growDamage(index, u1 * index * index, toughness_area, r.damage);
    r.softening += g.softening;
    r.released += g.released;
    r.damage = g.damage;
    r.ruptured = g.ruptured;
  }
  return r;
}

BeamSection mixedSection(double mode_I, double mode_II, double eta) {
  BeamSection s = fibreSection();
  s.fracture_energy_mode_I = mode_I;
  s.fracture_energy_mode_II = mode_II;
  s.mixed_mode_exponent = eta;
  return s;
}

TEST(SofteningLaw, BenzeggaghKenaneEnergy) {
  const BeamSection s = mixedSection(250, 800, 1.75);
  EXPECT_EQ(mixedModeToughness(s, 0), 250);
  EXPECT_EQ(mixedModeToughness(s, 1), 800);
  EXPECT_NEAR(mixedModeToughness(s, 0.5), 250 + 550 * std::pow(0.5, 1.75), 1e-12);
}

// Pure mode I, pure mode II and three mixities: the softening sums to G(beta) A, the damage
// reaches 1 at lambda_f = G A / U1.
TEST(SofteningLaw, ProportionalPathDissipatesTheMixedModeEnergy) {
  const BeamSection s = mixedSection(250, 800, 1.75);
  const double area = 49e-12, u1 = 2.0e-9;  // J at the strength
  for (const double beta : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double energy = mixedModeToughness(s, beta) * area;
    const double lambda_f = energy / u1;
    ASSERT_GT(lambda_f, 2);
    const PathResult r = drive(0, 1.2 * lambda_f, 200000, u1, energy, {});
    ASSERT_TRUE(r.ruptured) << beta;
    EXPECT_NEAR(r.softening, energy, kTolerance * energy) << "beta " << beta;
    // What the steps' discreteness adds is of the order of one step's increment.
    EXPECT_LT(r.released, 1e-4 * energy) << beta;
  }
}

TEST(SofteningLaw, UnloadAndReloadDissipateNothingAndTheTotalHolds) {
  const double area = 49e-12, u1 = 2.0e-9, energy = 250 * area, lambda_f = energy / u1;
  PathResult r = drive(0, 0.5 * (1 + lambda_f), 50000, u1, energy, {});
  ASSERT_FALSE(r.ruptured);
  const PathResult at_reversal = r;
  r = drive(0.5 * (1 + lambda_f), 0.3, 50000, u1, energy, r);  // unload
  EXPECT_EQ(r.softening, at_reversal.softening);
  EXPECT_EQ(r.damage, at_reversal.damage);
  r = drive(0.3, 0.5 * (1 + lambda_f), 50000, u1, energy, r);  // reload to where it was
  EXPECT_EQ(r.softening, at_reversal.softening);
  EXPECT_EQ(r.damage, at_reversal.damage);
  r = drive(0.5 * (1 + lambda_f), 1.2 * lambda_f, 100000, u1, energy, r);
  ASSERT_TRUE(r.ruptured);
  EXPECT_NEAR(r.softening, energy, kTolerance * energy);
}

TEST(SofteningLaw, BrittleBondReleasesWhatItStored) {
  const double u1 = 2.0e-9;
  const DamageGrowth g = growDamage(1.0001, u1 * 1.0001 * 1.0001, 0.5 * u1, 0);
  EXPECT_TRUE(g.ruptured);
  EXPECT_EQ(g.softening, 0);
  EXPECT_DOUBLE_EQ(g.released, u1 * 1.0001 * 1.0001);
}

TEST(SofteningLaw, NothingStoredStaysAtTheStrength) {
  // U0 = 0: lambda_f unbounded, D = 1 - 1/lambda, nothing dissipated.
  const DamageGrowth g = growDamage(2, 0, 1e-8, 0);
  EXPECT_FALSE(g.ruptured);
  EXPECT_DOUBLE_EQ(g.damage, 0.5);
  EXPECT_EQ(g.softening + g.released, 0);
}

// --- One bond between two discs in prescribed motion ---------------------------------------

// The second disc moves at v; both spin at omega (antisymmetric bending: the shear mode).
PrescribedPair moving(const BeamSection& s, Vec2 velocity, double omega) {
  PrescribedPair pair = prescribed(s, velocity);
  pair.world.particles.omega[0] = omega;
  pair.world.particles.omega[1] = omega;
  return pair;
}

double runToRupture(PrescribedPair& pair, Simulation& sim) {
  while (!pair.world.bonds.broken[0] && sim.steps() < 400000) sim.step();
  return sim.energy().fracture_dissipated;
}

TEST(Softening, UniaxialPullDissipatesTheModeIEnergyOfTheSection) {
  BeamSection s = fibreSection();
  s.fracture_energy_mode_I = 1000;  // J/m^2: lambda_f = 6.8
  s.fracture_energy_mode_II = 3000;
  PrescribedPair pair = prescribed(s, Vec2(kSpeed, 0));
  Simulation sim(pair.world, pair.params);
  const double strain_at_strength = s.tensile_strength / s.youngs_modulus;
  const double lambda_f = 2 * 1000 * s.youngs_modulus / (s.tensile_strength * s.tensile_strength * kD);
  const double peak_force = s.tensile_strength * s.area();
  double half_force_stretch = NAN;
  while (!pair.world.bonds.broken[0] && sim.steps() < 100000) {
    sim.step();
    if (std::isnan(half_force_stretch) && pair.stretch() > 2 * strain_at_strength * kD &&
        pair.axialForce() < 0.5 * peak_force)
      half_force_stretch = pair.stretch();
  }
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(pair.world.bonds.failureMode(0), FailureMode::Tensile);
  EXPECT_NEAR(pair.stretch(), lambda_f * strain_at_strength * kD, 1.01 * kSpeed * kStep);
  EXPECT_NEAR(half_force_stretch, 0.5 * (1 + lambda_f) * strain_at_strength * kD, 1.01 * kSpeed * kStep);
  const FractureAccount& f = sim.fracture();
  EXPECT_NEAR(f.mode_I, 1000 * s.area(), kTolerance * 1000 * s.area());
  EXPECT_EQ(f.mode_II, 0);
  EXPECT_EQ(f.crushing, 0);
  EXPECT_LT(f.released, 1e-3 * f.mode_I);  // no bond releases its energy in one step
}

// Antisymmetric bending (both discs spinning alike) with and without a pull: the bond's index
// is the larger of a = sigma_n / sigma_T and b = tau / tau_S, its mix beta = b^2 / (a^2 + b^2)
// stays as it started, and it dissipates G(beta) A.
TEST(Softening, MixedModePathsDissipateTheBenzeggaghKenaneEnergy) {
  struct Case {
    double shear_strength, speed, omega;
  };
  // tau / sigma_n = w / (2 L0) = 1/2 in antisymmetric bending; the pull adds to sigma_n only.
  for (const Case c : {Case{0.4e9, 0, 2e5}, Case{1.0e9, 0, 2e5}, Case{1.5e9, 0.3, 2e5}, Case{0.25e9, 0.05, 2e5}}) {
    BeamSection s = mixedSection(400, 1600, 2.0);
    s.shear_strength = c.shear_strength;
    PrescribedPair pair = moving(s, Vec2(c.speed, 0), c.omega);
    Simulation sim(pair.world, pair.params);
    sim.step();
    const BeamBondResult r = evaluateBeamBond(bondInput(pair.world, 0), s, 0);
    const FailureIndex f = failureIndex(r, s);
    const double beta = f.mode_II_share;
    runToRupture(pair, sim);
    ASSERT_TRUE(pair.world.bonds.broken[0]) << c.shear_strength;
    const double expected = mixedModeToughness(s, beta) * s.area();
    const FractureAccount& a = sim.fracture();
    EXPECT_NEAR(a.mode_I + a.mode_II, expected, kTolerance * expected) << "beta " << beta;
    EXPECT_NEAR(a.mode_II, beta * expected, kTolerance * expected) << "beta " << beta;
    EXPECT_LT(a.released, 1e-3 * expected);
  }
}

TEST(Softening, UnloadingFollowsTheSecantAndCompressionIsNotCracked) {
  const BeamSection s = fibreSection(1000);
  PrescribedPair pair = prescribed(s, Vec2(kSpeed, 0));
  Simulation sim(pair.world, pair.params);
  const double strain_at_strength = s.tensile_strength / s.youngs_modulus;
  const double lambda_f = 2 * 1000 * s.youngs_modulus / (s.tensile_strength * s.tensile_strength * kD);
  while (pair.stretch() < 0.5 * (1 + lambda_f) * strain_at_strength * kD) sim.step();
  const double stretch_at_reversal = pair.stretch();
  const double force_at_reversal = pair.axialForce();
  const double dissipated_at_reversal = sim.energy().fracture_dissipated;
  pair.world.particles.vx[1] = -kSpeed;
  const double k_axial = s.youngs_modulus * s.area() / kD;
  while (pair.stretch() > 0.5 * stretch_at_reversal) sim.step();
  EXPECT_NEAR(pair.axialForce() / pair.stretch(), force_at_reversal / stretch_at_reversal, 1e-9 * k_axial);
  EXPECT_LT(force_at_reversal / stretch_at_reversal, 0.5 * k_axial);  // it is damaged
  EXPECT_EQ(sim.energy().fracture_dissipated, dissipated_at_reversal);
  // Through zero into compression: the crack closes, the full axial stiffness again.
  while (pair.stretch() > -0.2 * strain_at_strength * kD) sim.step();
  EXPECT_NEAR(pair.axialForce() / pair.stretch(), k_axial, 1e-9 * k_axial);
  EXPECT_EQ(sim.energy().fracture_dissipated, dissipated_at_reversal);
  // Back out to the reversal point: still on the secant, nothing more dissipated.
  pair.world.particles.vx[1] = kSpeed;
  while (pair.stretch() < 0.99 * stretch_at_reversal) sim.step();
  EXPECT_EQ(sim.energy().fracture_dissipated, dissipated_at_reversal);
  EXPECT_FALSE(pair.world.bonds.broken[0]);
}

TEST(Softening, CrushingSoftensWithItsOwnEnergy) {
  BeamSection s = fibreSection(1000);
  s.crushing_fracture_energy = 600;  // lambda_f = 2 G E / (sigma_C^2 L0) = 6.4
  PrescribedPair pair = prescribed(s, Vec2(-kSpeed, 0));
  Simulation sim(pair.world, pair.params);
  runToRupture(pair, sim);
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(pair.world.bonds.failureMode(0), FailureMode::Compressive);
  EXPECT_EQ(pair.world.bonds.broken[0], BondArrays::kBrokenCrushed);
  // It crushes at the overlap 2 G / sigma_C, within a step.
  EXPECT_NEAR(pair.stretch(), -2 * 600 / s.compressive_strength, 1.01 * kSpeed * kStep);
  const FractureAccount& f = sim.fracture();
  EXPECT_NEAR(f.crushing, 600 * s.area(), kTolerance * 600 * s.area());
  EXPECT_EQ(f.mode_I + f.mode_II, 0);  // compression does not crack
  EXPECT_LT(f.released, 1e-3 * f.crushing);
}

// A section partly crushed, then broken by sliding while still compressed: its faces take over
// the compressive force it still carried (not the intact bond's), and store no more than it had.
TEST(Softening, APartlyCrushedSectionBrokenBySlidingHandsOnItsOwnForce) {
  BeamSection s = fibreSection(10);  // breaks by sliding soon after its shear strength
  s.crushing_fracture_energy = 600;  // crushes fully at an overlap of 0.49 um
  PrescribedPair pair = prescribed(s, Vec2(-kSpeed, 0));
  pair.world.particle_contact.normal_stiffness = 10 * s.youngs_modulus * s.area() / kD;
  pair.world.particle_contact.tangential_stiffness = 0.5 * pair.world.particle_contact.normal_stiffness;
  pair.world.deriveCrackContacts();
  Simulation sim(pair.world, pair.params);
  while (pair.stretch() > -0.25e-6) sim.step();
  ASSERT_GT(pair.world.bonds.crush_damage[0], 0.1);
  ASSERT_FALSE(pair.world.bonds.broken[0]);
  pair.world.particles.vx[1] = 0;  // hold the overlap, slide across
  pair.world.particles.vy[1] = kSpeed;
  double bond_force = 0;
  while (!pair.world.bonds.broken[0] && sim.steps() < 400000) {
    bond_force = pair.axialForce();
    sim.step();
  }
  ASSERT_EQ(pair.world.bonds.broken[0], BondArrays::kBrokenCrushed);
  EXPECT_NE(pair.world.bonds.failureMode(0), FailureMode::Compressive);
  const double overlap = -pair.stretch(), set = pair.world.bonds.face_set[0];
  EXPECT_GT(set, 0);
  EXPECT_LT(set, overlap);
  EXPECT_GE(sim.fracture().released, 0.0);
  sim.step();
  // The faces' push along x within 5 % of the bond's last (the step's slide and the dashpot).
  EXPECT_NEAR(pair.axialForce(), bond_force, 0.05 * std::abs(bond_force));
}

// The crushed faces take over at compressive stress 0 from the overlap the section crushed at:
// no force jump and no energy made at rupture, then the faces' stiffness on the further overlap.
TEST(Softening, CrushedFacesTakeOverFromTheirSetWithoutAJump) {
  BeamSection s = fibreSection(1000);
  s.crushing_fracture_energy = 600;
  PrescribedPair pair = prescribed(s, Vec2(-kSpeed, 0));
  pair.world.particle_contact.normal_stiffness = 10 * s.youngs_modulus * s.area() / kD;
  pair.world.particle_contact.tangential_stiffness = 0.5 * pair.world.particle_contact.normal_stiffness;
  pair.world.deriveCrackContacts();
  Simulation sim(pair.world, pair.params);
  runToRupture(pair, sim);
  ASSERT_EQ(pair.world.bonds.broken[0], BondArrays::kBrokenCrushed);
  const double set = pair.world.bonds.face_set[0];
  EXPECT_NEAR(set, -pair.stretch(), 1e-12);  // the overlap at rupture
  EXPECT_GE(sim.fracture().released, -1e-9 * sim.fracture().crushing);
  const double k = pair.world.crushed_contact[0].normal_stiffness;
  for (int n = 1; n <= 20; ++n) {
    sim.step();
    const double face_overlap = -pair.stretch() - set;  // one step of travel each
    EXPECT_NEAR(face_overlap, n * kSpeed * kStep, 1e-3 * kSpeed * kStep);
    // The faces' normal force alone (the dashpot's is a constant share of it at this speed).
    EXPECT_LE(-pair.axialForce(), 1.5 * k * face_overlap + 2 * pair.world.pairs.dashpot[0] * kSpeed) << n;
  }
}

TEST(Softening, BendingIsNotCrushing) {
  // Symmetric bending to twice the compressive strength on the compressed side: the tension
  // side fails first (softening), the section never crushes.
  BeamSection s = fibreSection(1000);
  s.tensile_strength = 2 * s.compressive_strength;
  PrescribedPair pair = prescribed(s, Vec2(0, 0));
  pair.world.particles.omega[0] = -1e5;
  pair.world.particles.omega[1] = 1e5;
  Simulation sim(pair.world, pair.params);
  runToRupture(pair, sim);
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(pair.world.bonds.failureMode(0), FailureMode::Tensile);
  EXPECT_EQ(sim.fracture().crushing, 0);
  EXPECT_GT(sim.fracture().mode_I, 0.99 * 1000 * s.area());
}

TEST(Softening, BrittleBondReleasesItsElasticEnergy) {
  const BeamSection s = fibreSection(0);
  PrescribedPair pair = prescribed(s, Vec2(kSpeed, 0));
  Simulation sim(pair.world, pair.params);
  runToRupture(pair, sim);
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(sim.softeningDissipated(), 0.0);
  const double released = 0.5 * s.tensile_strength * s.tensile_strength / s.youngs_modulus * s.area() * kD;
  EXPECT_NEAR(sim.fracture().released, released, 3e-3 * released);  // a step is 0.1 % of the stretch
  // The census: undamaged at rupture, its axial stress at the strength, no bending.
  const BondArrays& b = pair.world.bonds;
  ASSERT_EQ(b.failed_bond.size(), 1u);
  EXPECT_EQ(b.failed_damage[0], 0);
  EXPECT_NEAR(b.failed_axial_stress[0], s.tensile_strength, 2e-3 * s.tensile_strength);
  EXPECT_NEAR(b.failed_bending_stress[0], 0, 1e-6 * s.tensile_strength);
}

}  // namespace
}  // namespace chipdem
