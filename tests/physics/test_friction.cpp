// A non-rotating disc pressed on a tool face by a load inclined by phi from the face normal
// sticks when tan(phi) < mu and slides when tan(phi) > mu.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/integrator/simulation.h"

namespace chipdem {
namespace {

constexpr double kR = 3.5e-6, kT = 7e-6;

// Tangential travel of the disc along the rake face after `steps` under the inclined load.
double travelAlongFace(double phi_deg, double mu) {
  World w;
  w.thickness = kT;
  ToolGeometry g;
  g.rake_angle_rad = 20 * M_PI / 180;
  g.clearance_angle_rad = 10 * M_PI / 180;
  g.edge_radius = 2e-6;
  g.rake_face_length = 2e-4;
  g.flank_face_length = 1e-4;
  w.tool.shape.emplace(g);
  w.tool.contact = {1e5, 0.5e5, 0.5, mu};
  const Vec2 n(std::cos(g.rake_angle_rad), std::sin(g.rake_angle_rad));  // rake outward normal
  const Vec2 t(-std::sin(g.rake_angle_rad), std::cos(g.rake_angle_rad));  // up the face
  const Vec2 start = Vec2(0, g.edge_radius) + 50e-6 * t + (g.edge_radius + kR) * n;  // on the face
  w.particles.add(start.x(), start.y(), kR, 1760, kT, ParticleKind::Fibre);
  w.particles.inv_inertia[0] = 0;  // a block: sliding, no rolling
  const double F = 1e-3, phi = phi_deg * M_PI / 180;
  const Vec2 load = -F * (std::cos(phi) * n + std::sin(phi) * t);
  w.particles.setExternalLoad(0, load.x(), load.y());
  w.finaliseBonds();
  SimulationParams params;
  const double m = w.particles.mass[0];
  params.time_step = 0.02 * std::sqrt(m / 1e5);
  params.skin = 0.2 * kR;
  Simulation sim(w, params);
  for (int k = 0; k < 20000; ++k) sim.step();
  return (Vec2(w.particles.x[0], w.particles.y[0]) - start).dot(-t);
}

TEST(Friction, DiscSticksBelowAndSlidesAboveTheFrictionAngle) {
  const double mu = 0.3, friction_angle = std::atan(mu) * 180 / M_PI;
  const double stick = travelAlongFace(friction_angle - 2, mu);
  const double slide = travelAlongFace(friction_angle + 2, mu);
  // Sticking: only the tangential spring's deflection, F sin(phi) / K_t ~ 6e-9 m.
  EXPECT_LT(std::abs(stick), 2e-8);
  // Sliding: accelerated by F (sin phi - mu cos phi), far beyond the spring's deflection.
  EXPECT_GT(slide, 1e-6);
}

}  // namespace
}  // namespace chipdem
