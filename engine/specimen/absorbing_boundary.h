#pragma once
// Absorbing sides of a lattice workpiece, after Lysmer and Kuhlemeyer. Each bond that a side
// cuts (a lattice neighbour missing across it) is replaced by the semi-infinite chain of such
// bonds it belonged to: a dashpot sqrt(k m), the chain's impedance, along the bond for its axial
// stiffness k = EA/L and across it for its transverse stiffness 12EI/L^3 (m the disc's mass), so
// a wave leaves as if the chain went on; and a spring k L / R along it, the chain's static
// stiffness over the distance R to the load, so the side carries the static load the clamp
// would while reflecting only waves longer than about 8 pi R. Being the bond's own, the match
// holds per row of a layered lattice (a fibre row's end needs a dashpot some sevenfold stiffer
// than a matrix row's) and on ragged sides. A shear wave running along the fibres into a side is
// carried by the fibre rows' bending, which these dashpots do not match (most of it comes back);
// tests/physics/test_absorbing_boundary.cpp measures the rest.
#include <cstdint>
#include <vector>

#include "engine/model/bond_arrays.h"
#include "engine/model/boundary_anchors.h"
#include "engine/model/vec2.h"
#include "engine/world/world.h"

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
