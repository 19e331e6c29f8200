#pragma once
// Shared by the bond tests: a T300 fibre bond between 7 um discs, and two discs under prescribed
// motion (both clamped, the second with a set velocity), so the bond's strain is known exactly
// in time and the step of each failure event is predictable.
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"

namespace chipdem {

inline constexpr double kFibreDisc = 7e-6, kFibreDensity = 1760;

// For a few free discs of diameter d: a fifth of the critical time step, a skin of d / 10 and
// any overlap allowed.
inline SimulationParams fewDiscParams(const World& w, double d) {
  SimulationParams params;
  params.time_step = 0.2 * criticalTimeStep(w).time_step;
  params.skin = 0.1 * d;
  params.max_overlap_fraction = 1;
  return params;
}

// A bond of square section d x d between discs of diameter d, SI.
// Fracture energies, J/m^2: mode I, mode II (0: brittle) and crushing.
struct BondToughness {
  double mode_I = 0, mode_II = 0, crushing = 0;
};

inline BeamSection squareSection(double modulus, double d, double tensile, double shear,
                                 double compressive, BondToughness toughness = {}) {
  BeamSection s;
  s.youngs_modulus = modulus;
  s.width = d;
  s.thickness = d;
  s.tensile_strength = tensile;
  s.shear_strength = shear;
  s.compressive_strength = compressive;
  s.fracture_energy_mode_I = toughness.mode_I;
  s.fracture_energy_mode_II = toughness.mode_II;
  s.crushing_fracture_energy = toughness.crushing;
  return s;
}

// With G_I = G_II = fracture_energy (any mix the same) unless told otherwise.
inline BeamSection fibreSection(double fracture_energy = 0) {
  return squareSection(230e9, kFibreDisc, 3.1e9, 1.5e9, 2.45e9, {fracture_energy, fracture_energy, 0});
}

struct PrescribedPair {
  World world;
  SimulationParams params;
  double stretch() const { return world.particles.x[1] - world.particles.x[0] - kFibreDisc; }
  // Tension positive; the bond is the second disc's only interaction while it holds.
  double axialForce() const { return -world.particles.fx[1]; }
};

inline PrescribedPair prescribed(const BeamSection& s, Vec2 velocity_of_j) {
  constexpr double d = kFibreDisc;
  PrescribedPair p;
  World& w = p.world;
  w.thickness = d;
  w.particles.add(0, 0, 0.5 * d, kFibreDensity, d, ParticleKind::Fibre);
  w.particles.add(d, 0, 0.5 * d, kFibreDensity, d, ParticleKind::Fibre);
  w.bonds.add(0, 1, BondType::Fibre, d, 1, 0);
  w.bonds.sections[0] = s;
  w.particles.setClamped(0, true);
  w.particles.setClamped(1, true);
  w.particles.vx[1] = velocity_of_j.x();
  w.particles.vy[1] = velocity_of_j.y();
  w.finaliseBonds();
  p.params.time_step = 1e-10;
  p.params.skin = 0.1 * d;
  return p;
}

}  // namespace chipdem
