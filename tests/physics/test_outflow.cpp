// The outflow boundary (engine/integrator/outflow.h): a disc that crosses it leaves the model, and what
// it carries out is booked so that the energy balance and the momentum account still close.
// Checked against the closed forms: 1/2 m v^2 and m v for a free disc, plus 1/2 (E A / L0) delta^2
// for a stretched bond it is cut from, and the normal-spring energy of a contact it leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/integrator/diagnostics.h"
#include "engine/integrator/simulation.h"
#include "engine/laws/contact_laws.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = kFibreDisc;

// Open boundary at x = +20 d around the origin.
OutflowBoundary boundaryAt20d(double speed_bound = 1e3) {
  OutflowBoundary b;
  b.enabled = true;
  b.domain.lo = Vec2(-20 * kD, -20 * kD);
  b.domain.hi = Vec2(20 * kD, 20 * kD);
  b.speed_bound = speed_bound;
  return b;
}

SimulationParams paramsWith(const OutflowBoundary& b) {
  SimulationParams p;
  p.time_step = 1e-10;
  p.skin = 0.2 * kD;
  p.outflow = b;
  return p;
}

double kineticEnergy(const ParticleArrays& p, int i) {
  const double inertia = 0.5 * p.mass[i] * p.radius[i] * p.radius[i];
  return 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.5 * inertia * p.omega[i] * p.omega[i];
}

// A disc at rest at the origin and a free one flying out towards +x at 50 m/s, spinning.
World flyingDisc() {
  World w;
  w.thickness = kD;
  w.particles.add(0, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.particles.add(15 * kD, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.particles.vx[1] = 50;
  w.particles.vy[1] = 5;
  w.particles.omega[1] = 1e6;
  w.finaliseBonds();
  return w;
}

TEST(Outflow, FreeDiscCarriesOutItsKineticEnergyAndMomentum) {
  World w = flyingDisc();
  const double m = w.particles.mass[1];
  const double kinetic = kineticEnergy(w.particles, 1);
  SimulationParams params = paramsWith(boundaryAt20d());
  params.sleep = {true, 0.01, 10 * kD};  // sleep passes must leave a disc that has gone alone
  Simulation sim(w, params);
  const double initial = sim.energy().stored();
  const double crossing = 5 * kD / 50;
  while (sim.time() < 2 * crossing) sim.step();
  const OutflowAccount& out = sim.outflow();
  ASSERT_EQ(out.discs, 1);
  EXPECT_EQ(w.particles.asleep[1], kLeftDomain);
  EXPECT_EQ(out.fastest_disc, 1);
  EXPECT_NEAR(out.fastest_speed, std::hypot(50.0, 5.0), 1e-12 * 50);
  EXPECT_DOUBLE_EQ(out.mass, m);
  EXPECT_NEAR(out.momentum_x, m * 50, 1e-12 * m * 50);
  EXPECT_NEAR(out.momentum_y, m * 5, 1e-12 * m * 50);
  EXPECT_NEAR(out.energy, kinetic, 1e-12 * kinetic);
  // Taken out within half a skin beyond the boundary (the next list build), then frozen.
  const double x_out = w.particles.x[1];
  EXPECT_GT(x_out, 20 * kD);
  EXPECT_LT(x_out, 20 * kD + 0.5 * params.skin + 50 * params.time_step);
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_EQ(w.particles.x[1], x_out);
  EXPECT_EQ(w.particles.asleep[1], kLeftDomain);
  const EnergySnapshot e = sim.energy();
  EXPECT_NEAR(e.stored() + e.dissipated() + e.outflow, initial, 1e-12 * initial);
}

// Two fibre discs joined by a bond stretched by delta, moving out together; the boundary runs
// between them, so the leading disc goes and the bond is cut.
struct CutPair {
  World world;
  double delta = 2e-9;  // m, 0.03 % strain
};

CutPair stretchedPairAcrossTheBoundary() {
  CutPair c;
  World& w = c.world;
  w.thickness = kD;
  w.particles.add(19.5 * kD - c.delta, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.particles.add(20.5 * kD, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.bonds.add(0, 1, BondType::Fibre, kD, 1, 0);
  w.bonds.sections[0] = fibreSection();
  for (int i = 0; i < 2; ++i) w.particles.vx[i] = 20;
  w.particles.vy[1] = -3;
  w.finaliseBonds();
  return c;
}

TEST(Outflow, CutBondEnergyIsBookedAndMomentumIsConserved) {
  CutPair c = stretchedPairAcrossTheBoundary();
  World& w = c.world;
  const ParticleArrays& p = w.particles;
  Simulation sim(w, paramsWith(boundaryAt20d()));
  const BeamSection& s = w.bonds.sections[0];
  const double bond_energy = 0.5 * s.youngs_modulus * s.area() / kD * c.delta * c.delta;
  const double kinetic = kineticEnergy(p, 1);
  const double stored_before = sim.energy().stored();
  EXPECT_NEAR(sim.energy().bond, bond_energy, 1e-6 * bond_energy);
  const double px = p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1];
  const double py = p.mass[0] * p.vy[0] + p.mass[1] * p.vy[1];

  ASSERT_EQ(sim.applyOutflowBoundary(), 1);
  const OutflowAccount& out = sim.outflow();
  EXPECT_EQ(w.bonds.broken[0], 1);
  EXPECT_EQ(w.bonds.failureMode(0), FailureMode::Outflow);
  EXPECT_EQ(p.bonds_broken[0] + p.bonds_broken[1], 0);  // not a failure
  EXPECT_NEAR(out.energy, kinetic + bond_energy, 1e-6 * bond_energy);
  EXPECT_NEAR(sim.energy().stored() + out.energy, stored_before, 1e-13 * stored_before);

  // The disc left behind moves on force-free: momentum inside plus carried out stays put.
  for (int k = 0; k < 1000; ++k) sim.step();  // 0.3 d: still inside
  EXPECT_EQ(out.discs, 1);
  EXPECT_NEAR(p.mass[0] * p.vx[0] + out.momentum_x, px, 1e-14 * std::abs(px));
  EXPECT_NEAR(p.mass[0] * p.vy[0] + out.momentum_y, py, 1e-14 * std::abs(px));
  const EnergySnapshot e = sim.energy();
  EXPECT_NEAR(e.stored() + e.dissipated() + e.outflow, stored_before, 1e-12 * stored_before);
}

TEST(Outflow, ContactEnergyOfALeavingDiscIsBooked) {
  World w;
  w.thickness = kD;
  const double overlap = 0.02 * kD;
  w.particles.add(19.6 * kD, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.particles.add(20.6 * kD - overlap, 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  w.particle_contact.normal_stiffness = 1e5;
  w.particle_contact.tangential_stiffness = 0.5e5;
  w.finaliseBonds();
  Simulation sim(w, paramsWith(boundaryAt20d()));
  const double spring = normalSpringEnergy(overlap, w.particle_contact);
  EXPECT_NEAR(sim.energy().contact, spring, 1e-9 * spring);
  ASSERT_EQ(sim.applyOutflowBoundary(), 1);
  EXPECT_NEAR(sim.outflow().energy, spring, 1e-9 * spring);  // both at rest
  EXPECT_EQ(sim.energy().contact, 0);
  for (int k = 0; k < 100; ++k) sim.step();  // the disc left behind feels nothing
  EXPECT_EQ(w.particles.vx[0], 0);
}

TEST(Outflow, DiscFasterThanTheBoundStopsTheRun) {
  World w = flyingDisc();
  w.particles.vx[1] = 500;
  Simulation sim(w, paramsWith(boundaryAt20d(408)));
  try {
    while (sim.time() < 10 * kD / 500) sim.step();
    FAIL() << "a disc leaving at 500 m/s against a bound of 408 m/s was not stopped";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.particle(), 1);
    EXPECT_NE(what.find("disc 1 left the domain"), std::string::npos) << what;
    EXPECT_NE(what.find("above the bound of 408 m/s"), std::string::npos) << what;
  }
  EXPECT_GT(sim.outflow().fastest_speed, 408);
}

TEST(Outflow, OffByDefault) {
  World w = flyingDisc();
  SimulationParams params = paramsWith(boundaryAt20d());
  params.outflow.enabled = false;
  Simulation sim(w, params);
  while (sim.time() < 10 * kD / 50) sim.step();
  EXPECT_EQ(sim.outflow().discs, 0);
  EXPECT_GT(w.particles.x[1], 21 * kD);
  EXPECT_FALSE(SimulationParams{}.outflow.enabled);
}

}  // namespace
}  // namespace chipdem
