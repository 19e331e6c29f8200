// The softening (crack-band) bond: in a uniaxial pull the bond dissipates exactly G_c times its
// section, the stress falls linearly from the strength to zero at kappa_f, unloading follows
// the damaged secant without dissipating, and compression is carried undamaged.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/bond_softening.h"
#include "engine/run/simulation.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = kFibreDisc, kSpeed = 1.0, kStep = 1e-10;  // the fixture's step

// The second disc pulled along the bond at kSpeed.
PrescribedPair pull(const BeamSection& s) { return prescribed(s, Vec2(kSpeed, 0)); }

TEST(Softening, RuptureIndexIsTheCrackBandLength) {
  const BeamSection s = fibreSection(1000);
  const double expected = 2 * 1000 * s.youngs_modulus / (s.tensile_strength * s.tensile_strength * kD);
  EXPECT_NEAR(ruptureIndex(s, kD), expected, 1e-12 * expected);
  EXPECT_EQ(ruptureIndex(fibreSection(0), kD), 1.0);  // brittle
}

TEST(Softening, UniaxialPullDissipatesTheFractureEnergyOfTheSection) {
  const double fracture_energy = 1000;  // J/m^2: kappa_f = 6.8
  const BeamSection s = fibreSection(fracture_energy);
  PrescribedPair pair = pull(s);
  Simulation sim(pair.world, pair.params);
  const double strain_at_strength = s.tensile_strength / s.youngs_modulus;
  const double kappa_f = ruptureIndex(s, kD);
  const double peak_force = s.tensile_strength * s.area();
  double half_force_stretch = NAN;
  while (!pair.world.bonds.broken[0] && sim.steps() < 100000) {
    sim.step();
    if (std::isnan(half_force_stretch) && pair.stretch() > 2 * strain_at_strength * kD &&
        pair.axialForce() < 0.5 * peak_force)
      half_force_stretch = pair.stretch();
  }
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  // Rupture at kappa_f, within one step of travel.
  const double rupture_stretch = kappa_f * strain_at_strength * kD;
  EXPECT_NEAR(pair.stretch(), rupture_stretch, 1.01 * kSpeed * kStep);
  // Half the strength halfway down the linear softening branch (one step of travel).
  const double expected_half = 0.5 * (1 + kappa_f) * strain_at_strength * kD;
  EXPECT_NEAR(half_force_stretch, expected_half, 1.01 * kSpeed * kStep);
  // G_c per crack area: the Riemann sum over ~6,000 steps is within 0.1 %.
  const double dissipated = sim.energy().fracture_dissipated;
  EXPECT_NEAR(dissipated, fracture_energy * s.area(), 1e-3 * fracture_energy * s.area());
}

TEST(Softening, UnloadingFollowsTheSecantAndCompressionIsUndamaged) {
  const BeamSection s = fibreSection(1000);
  PrescribedPair pair = pull(s);
  Simulation sim(pair.world, pair.params);
  const double strain_at_strength = s.tensile_strength / s.youngs_modulus;
  const double kappa_f = ruptureIndex(s, kD);
  // Into the softening branch, halfway to rupture.
  const double target = 0.5 * (1 + kappa_f) * strain_at_strength * kD;
  while (pair.stretch() < target) sim.step();
  const double stretch_at_reversal = pair.stretch();
  const double force_at_reversal = pair.axialForce();
  const double dissipated_at_reversal = sim.energy().fracture_dissipated;
  pair.world.particles.vx[1] = -kSpeed;
  const double k_axial = s.youngs_modulus * s.area() / kD;
  while (pair.stretch() > 0.5 * stretch_at_reversal) sim.step();
  // The secant: force proportional to stretch, as the damage is frozen.
  EXPECT_NEAR(pair.axialForce() / pair.stretch(), force_at_reversal / stretch_at_reversal,
              1e-9 * k_axial);
  EXPECT_LT(force_at_reversal / stretch_at_reversal, 0.5 * k_axial);  // it is damaged
  EXPECT_EQ(sim.energy().fracture_dissipated, dissipated_at_reversal);
  // Through zero into compression: the full axial stiffness again.
  while (pair.stretch() > -0.2 * strain_at_strength * kD) sim.step();
  EXPECT_NEAR(pair.axialForce() / pair.stretch(), k_axial, 1e-9 * k_axial);
  EXPECT_FALSE(pair.world.bonds.broken[0]);
}

TEST(Softening, CompressionCrushesAtTheStrengthWhateverTheFractureEnergy) {
  const BeamSection s = fibreSection(1000);  // kappa_f = 6.8 in tension
  PrescribedPair pair = pull(s);
  pair.world.particles.vx[1] = -kSpeed;
  Simulation sim(pair.world, pair.params);
  while (!pair.world.bonds.broken[0] && sim.steps() < 100000) sim.step();
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(pair.world.bonds.failureMode(0), FailureMode::Compressive);
  const double crush_stretch = -s.compressive_strength / s.youngs_modulus * kD;
  EXPECT_NEAR(pair.stretch(), crush_stretch, 1.01 * kSpeed * kStep);
  EXPECT_EQ(sim.softeningDissipated(), 0.0);  // compression never damages
}

TEST(Softening, BrittleBondStoresNoSofteningEnergy) {
  const BeamSection s = fibreSection(0);
  PrescribedPair pair = pull(s);
  Simulation sim(pair.world, pair.params);
  while (!pair.world.bonds.broken[0] && sim.steps() < 100000) sim.step();
  ASSERT_TRUE(pair.world.bonds.broken[0]);
  EXPECT_EQ(sim.softeningDissipated(), 0.0);
  // The released elastic energy at the strength: 1/2 sigma_T^2 / E A L0, within one step.
  const double released = 0.5 * s.tensile_strength * s.tensile_strength / s.youngs_modulus * s.area() * kD;
  EXPECT_NEAR(sim.energy().fracture_dissipated, released, 3e-3 * released);  // a step is 0.1 % of the stretch
}

}  // namespace
}  // namespace chipdem
