// A bond that fails in compression hands its force and energy on to the crack-face contact
// unchanged: the two discs then separate with exactly the bond's axial energy,
// v_rel = delta sqrt(k_bond / m_eq). (A crack face stiffer than the bond, as before, launched
// them sqrt(K_contact / k_bond) ~ 5 times faster, from energy booked as negative fracture.)
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = 14e-6, kDensity = 1250;

BeamSection matrixSection() { return squareSection(4e9, kD, 90e6, 80e6, 250e6); }

// Two free matrix discs joined by a matrix bond, pushed together by `strain` of the rest length.
World compressedPair(double strain) {
  World w;
  w.thickness = kD;
  w.particles.add(0, 0, 0.5 * kD, kDensity, kD, ParticleKind::Matrix);
  w.particles.add(kD * (1 - strain), 0, 0.5 * kD, kDensity, kD, ParticleKind::Matrix);
  w.bonds.add(0, 1, BondType::Matrix, kD, 1, 0);
  w.bonds.sections[static_cast<int>(BondType::Matrix)] = matrixSection();
  w.finaliseBonds();
  w.particle_contact = {100e9 * kD, 50e9 * kD, 0, 0};  // the default contact, undamped
  w.deriveCrackContacts();
  return w;
}

TEST(CrackContact, AsStiffAsTheBondUpToAQuarterRadiusOfOverlap) {
  const World w = compressedPair(0);
  const ContactParams& c = w.crack_contact[static_cast<int>(BondType::Matrix)];
  // The matrix bond reaches its strength at 250 MPa / 4 GPa = 0.0625 of the diameter, less than
  // the quarter radius (0.125 diameters): the faces compact at the bond's stiffness to there.
  const double k_bond = 4e9 * kD * kD / kD, knee = 0.125 * kD;
  EXPECT_DOUBLE_EQ(normalSpringForce(0.5 * knee, c), k_bond * 0.5 * knee);
  EXPECT_DOUBLE_EQ(normalSpringEnergy(knee, c), 0.5 * k_bond * knee * knee);
  // Beyond it, as stiff as an ordinary contact (compacted faces interpenetrate no more).
  const double step = 1e-3 * knee;
  EXPECT_NEAR((normalSpringForce(knee + step, c) - normalSpringForce(knee, c)) / step, 100e9 * kD,
              1e-6 * 100e9 * kD);
}

TEST(CrackContact, CompressiveFailureHandsOnTheBondsEnergy) {
  // Compressed to 0.9 of the failure strain and closing fast enough to reach 1.05 of it: the
  // bond fails on the way in, the crack face carries on, the pair rebounds and separates.
  const double knee = 250e6 / 4e9 * kD, k_bond = 4e9 * kD;
  const double delta0 = 0.9 * knee, delta_max = 1.05 * knee;
  World w = compressedPair(delta0 / kD);
  const double m_eq = 0.5 * w.particles.mass[0];
  const double closing = std::sqrt(k_bond * (delta_max * delta_max - delta0 * delta0) / m_eq);
  w.particles.vx[0] = 0.5 * closing;
  w.particles.vx[1] = -0.5 * closing;
  const double energy = 0.5 * m_eq * closing * closing + 0.5 * k_bond * delta0 * delta0;
  const SimulationParams params = fewDiscParams(w, kD);
  omp_set_num_threads(1);  // two discs: threads would only add barriers
  Simulation sim(w, params);
  for (int k = 0; k < 8000; ++k) sim.step();  // a half period of the soft spring: ~3,800
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_TRUE(w.bonds.broken[0]);
  EXPECT_EQ(w.bonds.failureMode(0), FailureMode::Compressive);
  const ParticleArrays& p = w.particles;
  ASSERT_GT(p.x[1] - p.x[0], kD) << "the discs should have separated";
  // Undamped and elastic throughout: the separation speed carries all the energy.
  const double expected = std::sqrt(2 * energy / m_eq);
  EXPECT_NEAR(p.vx[1] - p.vx[0], expected, 1e-3 * expected);
  // Nothing is released or created at the break (a stiffer crack face booked -24 times the
  // bond's energy here), up to the step the bond fails late by: (K - k_bond)(v dt)^2 / 2 <
  // 4e-11 J here (v ~ 57 m/s at the knee, dt 1.3e-10 s).
  EXPECT_NEAR(sim.energy().fracture_dissipated, 0.0, 2e-3 * energy);
}

TEST(CrackContact, ThePairJoinsTheContactListInTheStepItsBondBreaks) {
  // The pair list leaves out bonded pairs; the crack face must push in the very step the bond
  // fails, with the crack law's spring at that step's overlap.
  // Closing fast enough to reach 1.05 of the compressive failure strain, as above.
  const double knee = 250e6 / 4e9 * kD, k_bond = 4e9 * kD, delta0 = 0.9 * knee;
  World w = compressedPair(delta0 / kD);
  const double m_eq = 0.5 * w.particles.mass[0];
  const double closing = std::sqrt(k_bond * (1.05 * 1.05 - 0.9 * 0.9) * knee * knee / m_eq);
  w.particles.vx[0] = 0.5 * closing;
  w.particles.vx[1] = -0.5 * closing;
  const SimulationParams params = fewDiscParams(w, kD);
  omp_set_num_threads(1);
  Simulation sim(w, params);
  int steps = 0;
  for (; steps < 20000 && !w.bonds.broken[0]; ++steps) {
    ASSERT_EQ(w.pairs.size(), 0u) << "a bonded pair in the contact list, step " << steps;
    sim.step();
  }
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_TRUE(w.bonds.broken[0]);
  ASSERT_EQ(w.bonds.failureMode(0), FailureMode::Compressive);
  ASSERT_EQ(w.pairs.size(), 1u);
  EXPECT_EQ(w.pairs.bond[0], 0);
  const double overlap = kD - (w.particles.x[1] - w.particles.x[0]);
  ASSERT_GT(overlap, 0);
  // Undamped, head-on: the force on disc 1 is the crack spring's, along +x (away from disc 0);
  // the broken bond adds nothing, so it is the disc's whole force.
  EXPECT_DOUBLE_EQ(w.particles.fx[1],
                   normalSpringForce(overlap, w.crack_contact[static_cast<int>(BondType::Matrix)]));
}

}  // namespace
}  // namespace chipdem
