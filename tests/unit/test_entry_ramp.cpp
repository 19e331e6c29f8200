// specimen.entry_ramp_mm: the workpiece's free surface rises linearly from the machined surface
// at its front face (x = 0) to the full height at x = ramp; beyond, and with no ramp, it is flat.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

constexpr double kD = 10e-6, kFloor = 100e-6, kHeight = 200e-6, kRamp = 100e-6;

// The highest disc centre in the column x in [x_lo, x_hi).
double topIn(const World& w, double x_lo, double x_hi) {
  double top = -1;
  for (std::size_t i = 0; i < w.particles.size(); ++i)
    if (w.particles.x[i] >= x_lo && w.particles.x[i] < x_hi) top = std::max(top, w.particles.y[i]);
  return top;
}

World block(double ramp) {
  LatticeSpec s;
  s.disc_diameter = kD;
  s.fibre_orientation_rad = 0;
  s.width = 400e-6;
  s.height = kHeight;
  s.floor_behind = 50e-6;
  s.floor_height = kFloor;
  s.entry_ramp = ramp;
  s.fibre_density = s.matrix_density = 1500;
  s.thickness = kD;
  World w;
  buildLattice(s, w);
  return w;
}

TEST(EntryRamp, TheSurfaceRisesOverTheRampAndIsFlatBeyond) {
  const World ramped = block(kRamp), flat = block(0);
  // Halfway up the ramp the surface is halfway between the floor and the top, within a row.
  const double row = kD * 0.8660254;
  EXPECT_NEAR(topIn(ramped, 45e-6, 55e-6), kFloor + 0.5 * (kHeight - kFloor) - 0.5 * kD, row + 0.5 * kD);
  // Past the ramp, and without one, the full height (one radius below it).
  EXPECT_NEAR(topIn(ramped, 200e-6, 210e-6), topIn(flat, 200e-6, 210e-6), 1e-12);
  EXPECT_NEAR(topIn(flat, 45e-6, 55e-6), topIn(flat, 200e-6, 210e-6), 1e-12);
  // The ramp takes material away, never adds it.
  EXPECT_LT(ramped.particles.size(), flat.particles.size());
  // Behind the front face the floor is the machined surface either way.
  EXPECT_NEAR(topIn(ramped, -40e-6, -10e-6), topIn(flat, -40e-6, -10e-6), 1e-12);
}

}  // namespace
}  // namespace chipdem
