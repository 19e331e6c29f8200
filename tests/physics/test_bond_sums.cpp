// The bond phase adds each bond's terms to its two discs whichever way the bond is evaluated:
// the block's tight loop (which holds a disc's sums in registers over its consecutive bonds),
// the reduction for bonds turned by 7 to 45 degrees, or the general law out of line (turned
// beyond 45 degrees). Newton's third law is the check: the discs' forces sum to zero, and
// their torques balance the moments of their forces (the beam's end moments and its shear
// force are one couple). A term lost or added twice between the paths breaks both.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <random>

#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "tests/physics/fibre_bond_fixtures.h"

namespace chipdem {
namespace {

constexpr double kD = 14e-6, kDensity = 1250;

// Disc 0 bonded to `count` discs around it (72 degrees apart for five: no two touch), each
// bond's rest direction turned from its actual one by turned_deg[q] degrees, the discs
// displaced by up to 1 % and rotated a little, so every bond carries force and moment. The
// strengths are out of reach: no bond breaks.
World star(const std::vector<double>& turned_deg, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  World w;
  w.thickness = kD;
  w.particles.add(0, 0, 0.5 * kD, kDensity, kD, ParticleKind::Matrix);
  const int count = static_cast<int>(turned_deg.size());
  for (int q = 0; q < count; ++q) {
    const double angle = 2 * M_PI * q / count + 0.02 * u(rng), r = kD * (1 + 0.01 * u(rng));
    w.particles.add(r * std::cos(angle), r * std::sin(angle), 0.5 * kD, kDensity, kD, ParticleKind::Matrix);
    const double rest = angle - turned_deg[q] * M_PI / 180;
    w.bonds.add(0, q + 1, BondType::Matrix, kD, std::cos(rest), std::sin(rest));
  }
  for (std::size_t q = 0; q < w.particles.size(); ++q) {
    w.particles.rotation[q] = 0.01 * u(rng);
    w.particles.omega[q] = 1e4 * u(rng);
    w.particles.vx[q] = 0.1 * u(rng);
    w.particles.vy[q] = 0.1 * u(rng);
  }
  w.bonds.sections[static_cast<int>(BondType::Matrix)] = squareSection(4e9, kD, 1e30, 1e30, 1e30);
  w.bonds.damping_time_by_type[static_cast<int>(BondType::Matrix)] = 1e-9;
  w.finaliseBonds();
  w.particle_contact = {100e9 * kD, 50e9 * kD, 0, 0};
  w.deriveCrackContacts();
  return w;
}

struct Balance {
  double force_x, force_y, moment;  // sums
  double scale_force, scale_moment;  // sums of magnitudes
};

Balance balanceOf(const ParticleArrays& p) {
  Balance b{0, 0, 0, 0, 0};
  for (std::size_t q = 0; q < p.size(); ++q) {
    const double moment_of_force = p.x[q] * p.fy[q] - p.y[q] * p.fx[q];
    b.force_x += p.fx[q];
    b.force_y += p.fy[q];
    b.moment += p.torque[q] + moment_of_force;
    b.scale_force += std::abs(p.fx[q]) + std::abs(p.fy[q]);
    b.scale_moment += std::abs(p.torque[q]) + std::abs(moment_of_force);
  }
  return b;
}

// Tolerance 1e-12 of the terms' magnitudes: a few roundings of each of a dozen terms (1e-16
// each); a lost term is of the order of the magnitudes themselves.
void expectBalanced(const std::vector<double>& turned_deg, int seed) {
  std::mt19937_64 rng(seed);
  World w = star(turned_deg, rng);
  const SimulationParams params = fewDiscParams(w, kD);
  omp_set_num_threads(1);
  Simulation sim(w, params);
  sim.step();
  omp_set_num_threads(omp_get_num_procs());
  for (std::size_t k = 0; k < w.bonds.size(); ++k) ASSERT_FALSE(w.bonds.broken[k]);
  ASSERT_EQ(w.pairs.size(), 0u) << "no contact: the bonds' terms alone";
  const Balance b = balanceOf(w.particles);
  ASSERT_GT(b.scale_force, 0);
  EXPECT_LE(std::abs(b.force_x), 1e-12 * b.scale_force);
  EXPECT_LE(std::abs(b.force_y), 1e-12 * b.scale_force);
  EXPECT_LE(std::abs(b.moment), 1e-12 * b.scale_moment);
}

TEST(BondSums, QuietBondsOfOneDiscBalance) { expectBalanced({0, 2, -3, 1, -1}, 1); }

// Bonds turned by 20 and 30 degrees (the reduction) and by 60 (the general law, out of line)
// among quiet ones of the same disc, at each position in its run of bonds.
TEST(BondSums, BondsOnEveryPathAmongOneDiscsRunBalance) {
  const std::vector<std::vector<double>> layouts = {
      {0, 60, 2, 20, -1}, {60, 0, 30, 1, -2}, {2, -1, 0, 20, 60}, {-60, 0, 1, -30, 0}, {60, 60, 0, 0, 20}};
  int seed = 2;
  for (const auto& layout : layouts) {
    SCOPED_TRACE(::testing::Message() << "layout " << seed - 1);
    expectBalanced(layout, seed++);
  }
}

}  // namespace
}  // namespace chipdem
