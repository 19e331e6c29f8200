#pragma once
// Shared by the tests that need a team to run the step: a dense granular packing (no bonds) of
// 40 x 40 discs, more than kParallelMinParticles.
#include <cmath>
#include <cstdint>

#include "engine/integrator/simulation.h"

namespace chipdem {

inline constexpr double kPackingRadius = 0.5e-3, kPackingThickness = 1e-3, kPackingDensity = 1600;  // m, m, kg/m^3

// A triangular packing, slightly compressed, with random velocities and spins (a fixed seed).
inline World granularPacking() {
  World w;
  w.thickness = kPackingThickness;
  const double a = 2 * kPackingRadius * 0.999, row = a * std::sqrt(3.0) / 2;
  std::uint64_t s = 12345;
  const auto uniform = [&s] {  // in [-1, 1)
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1.0p-52 - 1;
  };
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) {
      const std::size_t k = w.particles.add((c + 0.5 * (r % 2)) * a, r * row, kPackingRadius, kPackingDensity,
                                            kPackingThickness, ParticleKind::Fibre);
      w.particles.vx[k] = 0.5 * uniform();
      w.particles.vy[k] = 0.5 * uniform();
      w.particles.omega[k] = 0.5 / kPackingRadius * uniform();
    }
  w.particle_contact = ContactParams{1e5, 2.0 / 7.0 * 1e5, 0.05, 0.5};
  w.finaliseBonds();
  return w;
}

// dt = 2e-7 s is about 1/40 of a binary contact's duration (bench/compare_lammps.cpp).
inline SimulationParams packingParams(double time_step) { return SimulationParams{time_step, 0.0, 1e-4, 0.5, {}, {}}; }

}  // namespace chipdem
