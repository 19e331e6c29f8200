#pragma once
// A bond's law input and damage from the World's current state, for the evaluations outside
// the bond phase (energies, the disc stress of tests, the frames' bond stress). The bond phase
// builds the same input from the same arrays, so an elastic output (energy, stress) computed
// here between two steps is the phase's own to the last bit: positions, rotations and damage
// have not changed since (the kick changes only velocities).
#include <cstdint>

#include "engine/laws/beam_bond.h"
#include "engine/laws/bond_softening.h"
#include "engine/world/world.h"

namespace chipdem {

inline BeamBondInput bondInput(const World& w, std::int32_t k) {
  const ParticleArrays& p = w.particles;
  const BondArrays& b = w.bonds;
  const std::int32_t i = b.i[k], j = b.j[k];
  return {Vec2(p.x[j] - p.x[i], p.y[j] - p.y[i]), Vec2(p.vx[j] - p.vx[i], p.vy[j] - p.vy[i]),
          p.rotation[i], p.rotation[j], p.omega[i], p.omega[j],
          Vec2(b.rest(k).dir_x, b.rest(k).dir_y), b.rest(k).length};
}

inline BondDamage bondDamage(const BondArrays& b, std::int32_t k) { return {b.damage[k], b.crush_damage[k]}; }

// The bond's result at the current state (its damping at the current velocities).
inline BeamBondResult evaluateBond(const World& w, std::int32_t k) {
  const BondArrays& b = w.bonds;
  return evaluateBeamBond(bondInput(w, k), b.sections[b.type[k]], b.damping_time_by_type[b.type[k]],
                          bondDamage(b, k));
}

}  // namespace chipdem
