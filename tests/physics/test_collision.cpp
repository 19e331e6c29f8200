// Head-on and oblique collisions of two free discs against the analytic linear spring-dashpot
// solution, energy conservation without damping, and momentum conservation.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/integrator/simulation.h"

namespace chipdem {
namespace {

constexpr double kRadius = 3.5e-6, kThickness = 7e-6, kDensity = 1760;

struct Pair {
  World world;
  double reduced_mass;
};

Pair twoDiscs(double alpha, double mu, Vec2 v_b, double offset_y = 0) {
  Pair p;
  World& w = p.world;
  w.thickness = kThickness;
  w.particles.add(0, 0, kRadius, kDensity, kThickness, ParticleKind::Fibre);
  const double reach = 2 * kRadius + 1e-8;
  w.particles.add(std::sqrt(reach * reach - offset_y * offset_y), offset_y, kRadius, kDensity,
                  kThickness, ParticleKind::Fibre);
  w.particles.vx[1] = v_b.x();
  w.particles.vy[1] = v_b.y();
  w.particle_contact.normal_stiffness = 1e5;
  w.particle_contact.tangential_stiffness = 0.5e5;
  w.particle_contact.damping_ratio = alpha;
  w.particle_contact.friction_coefficient = mu;
  w.finaliseBonds();
  p.reduced_mass = 0.5 * w.particles.mass[0];
  return p;
}

// Linear spring-dashpot whose contact ends when the (repulsive-only) force returns to zero:
// delta(t) = v0/w e^{-b t} sin(w t); the force K delta + c delta' vanishes at
// w t_c = pi - atan2(2 b w, w^2 - b^2). For alpha -> 0 this is exp(-alpha pi / sqrt(1 - alpha^2)).
struct Analytic {
  double restitution, contact_time;
};
Analytic analytic(double alpha, double stiffness, double reduced_mass) {
  const double w0 = std::sqrt(stiffness / reduced_mass), b = alpha * w0;
  const double w = std::sqrt(w0 * w0 - b * b);
  const double tc = (M_PI - std::atan2(2 * b * w, w * w - b * b)) / w;
  const double e = -std::exp(-b * tc) * (std::cos(w * tc) - b / w * std::sin(w * tc));
  return {e, tc};
}

struct Measured {
  double restitution, contact_time;
};
Measured collide(Pair& p, double v0) {
  const Analytic a = analytic(p.world.particle_contact.damping_ratio,
                              p.world.particle_contact.normal_stiffness, p.reduced_mass);
  SimulationParams params;
  params.time_step = a.contact_time / 2000;
  params.skin = 0.2 * kRadius;
  Simulation sim(p.world, params);
  const ParticleArrays& q = p.world.particles;
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 200000 && t_end < 0; ++k) {
    sim.step();
    const double gap = q.x[1] - q.x[0] - 2 * kRadius;
    const bool touching = std::hypot(q.x[1] - q.x[0], q.y[1] - q.y[0]) < 2 * kRadius;
    if (touching && t_start < 0) t_start = sim.time();
    // Contact ends when the discs stop pushing: relative velocity positive and force zero.
    if (t_start >= 0 && q.fx[1] == 0 && q.vx[1] - q.vx[0] > 0) t_end = sim.time();
    (void)gap;
  }
  return {(q.vx[1] - q.vx[0]) / v0, t_end - t_start};
}

class RestitutionTest : public ::testing::TestWithParam<double> {};

TEST_P(RestitutionTest, MatchesAnalyticSpringDashpot) {
  const double alpha = GetParam(), v0 = 1.0;
  Pair p = twoDiscs(alpha, 0.0, Vec2(-v0, 0));
  const Analytic a = analytic(alpha, 1e5, p.reduced_mass);
  const Measured m = collide(p, v0);
  // Tolerance: 0.2 % on e and on the contact time (time step t_c / 2000).
  EXPECT_NEAR(m.restitution, a.restitution, 2e-3 * a.restitution) << "alpha " << alpha;
  EXPECT_NEAR(m.contact_time, a.contact_time, 2e-3 * a.contact_time) << "alpha " << alpha;
  if (alpha <= 0.05) {  // the textbook formula holds in the small-damping limit
    const double textbook = std::exp(-alpha * M_PI / std::sqrt(1 - alpha * alpha));
    EXPECT_NEAR(m.restitution, textbook, 2e-2 * textbook);
  }
}
INSTANTIATE_TEST_SUITE_P(Alphas, RestitutionTest, ::testing::Values(0.0, 0.02, 0.1, 0.3, 0.6));

TEST(Collision, EnergyConservedWithoutDamping) {
  Pair p = twoDiscs(0.0, 0.0, Vec2(-1.0, 0));
  SimulationParams params;
  params.time_step = analytic(0, 1e5, p.reduced_mass).contact_time / 2000;
  params.skin = 0.2 * kRadius;
  Simulation sim(p.world, params);
  const double e0 = sim.energy().stored();
  double worst = 0;
  for (int k = 0; k < 6000; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(sim.energy().stored() - e0) / e0);
  }
  // Velocity Verlet: O(dt^2) energy error, 1e-5 of the kinetic energy at dt = t_c / 2000.
  EXPECT_LT(worst, 1e-5);
}

TEST(Collision, MomentumConservedInObliqueFrictionalImpact) {
  Pair p = twoDiscs(0.3, 0.5, Vec2(-1.0, -0.4), 0.8 * kRadius);
  p.world.particles.omega[0] = 2e5;
  SimulationParams params;
  params.time_step = analytic(0.3, 1e5, p.reduced_mass).contact_time / 500;
  params.skin = 0.2 * kRadius;
  Simulation sim(p.world, params);
  const ParticleArrays& q = p.world.particles;
  auto linear = [&] {
    return Vec2(q.mass[0] * q.vx[0] + q.mass[1] * q.vx[1], q.mass[0] * q.vy[0] + q.mass[1] * q.vy[1]);
  };
  auto angular = [&] {
    double l = 0;
    for (int i = 0; i < 2; ++i)
      l += q.mass[i] * (q.x[i] * q.vy[i] - q.y[i] * q.vx[i]) +
           0.5 * q.mass[i] * q.radius[i] * q.radius[i] * q.omega[i];
    return l;
  };
  const Vec2 p0 = linear();
  const double l0 = angular();
  bool touched = false;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    touched |= q.fx[1] != 0;
  }
  ASSERT_TRUE(touched);
  EXPECT_NEAR((linear() - p0).norm(), 0.0, 1e-12 * p0.norm());
  EXPECT_NEAR(angular(), l0, 1e-9 * std::abs(l0));
  EXPECT_NE(q.omega[1], 0.0);  // friction spun the second disc
}

}  // namespace
}  // namespace chipdem
