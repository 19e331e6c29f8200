// A fibre released from tension (issue 5, "Stable region"): the unloading wave runs into the
// chain at c = sqrt(E A L0 / m) and leaves the released part moving at sigma / sqrt(rho E)
// (rho = m / (A L0)), the recoil speed that bounds how fast brittle failure can eject a disc
// (engine/integrator/domain.h). 1-D wave solution of a bar under uniform stress whose end is freed.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/integrator/domain.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr int kDiscs = 201;
constexpr double kD = kFibreDisc;

// A free chain of fibre discs stretched uniformly to `stress`, at rest.
World stretchedChain(const BeamSection& s, double stress) {
  const double strain = stress / s.youngs_modulus;
  World w;
  w.thickness = kD;
  for (int k = 0; k < kDiscs; ++k)
    w.particles.add(k * kD * (1 + strain), 0, 0.5 * kD, kFibreDensity, kD, ParticleKind::Fibre);
  for (int k = 0; k + 1 < kDiscs; ++k) w.bonds.add(k, k + 1, BondType::Fibre, kD, 1, 0);
  w.bonds.sections[0] = s;
  w.finaliseBonds();
  return w;
}

struct Released {
  double wave_speed, recoil_speed;  // m/s, analytic
  double end_speed;                 // m/s, mean of the discs the wave has passed, halfway
  int front;                        // first disc from the left end still at under half speed
};

Released releaseHalfAStrength() {
  const BeamSection s = fibreSection();
  const double stress = 0.5 * s.tensile_strength;
  World w = stretchedChain(s, stress);
  const double m = w.particles.mass[0];
  Released r;
  r.wave_speed = std::sqrt(s.youngs_modulus * s.area() * kD / m);
  BeamSection at_stress = s;
  at_stress.tensile_strength = stress;
  at_stress.compressive_strength = 0;
  r.recoil_speed = recoilSpeed(at_stress, kD, m);
  SimulationParams params;
  params.time_step = 0.5 * criticalTimeStep(w).time_step;
  params.skin = 0.1 * kD;
  Simulation sim(w, params);
  const double quarter = 0.25 * kDiscs * kD / r.wave_speed;  // the front reaches disc ~50
  while (sim.time() < quarter) sim.step();
  double sum = 0;
  const int behind = kDiscs / 8;  // well behind the front and its dispersive ringing
  for (int k = 0; k < behind; ++k) sum += w.particles.vx[k];
  r.end_speed = sum / behind;
  r.front = 0;
  while (r.front < kDiscs && w.particles.vx[r.front] > 0.5 * r.recoil_speed) ++r.front;
  return r;
}

TEST(FibreRecoil, ReleasedEndMovesAtStressOverImpedance) {
  const Released r = releaseHalfAStrength();
  // The left end moves towards the chain (+x); 1 % covers the lattice's dispersion (measured
  // 0.1 %).
  EXPECT_NEAR(r.end_speed, r.recoil_speed, 0.01 * r.recoil_speed);
}

TEST(FibreRecoil, UnloadingWaveRunsAtTheBarWaveSpeed) {
  const Released r = releaseHalfAStrength();
  // Front at c t / d = 50 discs; within 2 discs (4 %).
  EXPECT_NEAR(r.front, 0.25 * kDiscs, 2);
  EXPECT_GT(r.wave_speed, 1e4);  // T300: about 11 km/s; a sanity check of the set-up's units
}

}  // namespace
}  // namespace chipdem
