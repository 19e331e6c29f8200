#pragma once
// Absorbing sides of a lattice workpiece, after Lysmer and Kuhlemeyer. Each bond that a side
// cuts (a lattice neighbour missing across it) is replaced by the semi-infinite chain of such
// bonds it belonged to: along the bond, a dashpot sqrt(k m), the chain's impedance (k = EA/L of
// the bond's type, m the disc's mass), so a wave leaves as if the chain went on, and a spring
// k L / R, the chain's static stiffness over the distance R to the load, so the side carries the
// static load the clamp would while reflecting only waves longer than about 8 pi R. Being the
// bond's own, the match holds per row of a layered lattice (a fibre row's end needs a dashpot
// some sevenfold stiffer than a matrix row's) and on ragged sides. Shear reaches the side
// through the inclined bonds' axial parts: with the discs free to turn, a beam's bending carries
// no long-wave shear. On a uniform lattice of such bonds the dashpots are 1.22 times the
// continuum's P impedance and 0.71 times its S impedance: about 1 % and 3 % of a plane wave's
// energy come back (tests/physics/test_absorbing_boundary.cpp measures it on the material).
#include <cstdint>
#include <vector>

#include "engine/model/bond_arrays.h"
#include "engine/model/boundary_anchors.h"
#include "engine/model/vec2.h"
#include "engine/run/world.h"

namespace chipdem {

// One side: each bond it cuts, as the disc inside, the bond's direction (unit, outwards) and its
// type.
struct BoundarySide {
  std::vector<std::int32_t> discs;
  std::vector<Vec2> directions;
  std::vector<BondType> types;
  Vec2 outward{0, 0};  // unit normal out of the workpiece
  std::size_t size() const { return discs.size(); }
};

// Adds the side's dashpots and springs to w.boundary (after the bond sections are set);
// spring_distance R > 0, m.
void addAbsorbingSide(World& w, const BoundarySide& side, double spring_distance);

}  // namespace chipdem
