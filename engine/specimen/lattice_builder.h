#pragma once
// UD-CFRP specimen: a triangular lattice of discs with one lattice direction along the fibre
// axis, rows alternating fibre/matrix to give V_f, clipped to the workpiece rectangle, bonded
// to lattice neighbours; each side (bottom, ahead, behind) clamped in a band, absorbing or free.
#include <cstdint>

#include "engine/world/world.h"
#include "engine/specimen/absorbing_boundary.h"

namespace chipdem {

// What holds a side of the workpiece: a clamped band, absorbing dashpots and springs
// (absorbing_boundary.h), or nothing.
enum class SideKind : std::uint8_t { Clamped, Absorbing, Free };

struct LatticeSpec {
  double disc_diameter = 0;          // m
  double fibre_orientation_rad = 0;  // angle from +x to the fibre axis
  double fibre_volume_fraction = 0.6;
  double width = 0, height = 0;      // workpiece [0, width] x [base, height], m
  double base = 0;                   // m, the bottom face's height
  double floor_behind = 0;           // m: floor [-floor_behind, 0] x [0, floor_height] as well
  double floor_height = 0;           // m: the machined surface
  // m: the free surface rises from the machined surface at x = 0 to the full height at x =
  // entry_ramp (0: a vertical front face), so that the tool enters the depth of cut gradually.
  double entry_ramp = 0;
  double clamp_band = 0;             // m, of the clamped sides
  SideKind bottom = SideKind::Clamped, ahead = SideKind::Clamped, behind = SideKind::Free;
  double fibre_density = 0, matrix_density = 0;  // kg/m^3, mass scaling included
  double thickness = 0;              // out-of-plane, m
};

// Row k (counted across the fibres) is a fibre row when floor((k+1) V_f) > floor(k V_f):
// the most even spread of fibre rows with the given share.
bool isFibreRow(long row, double fibre_volume_fraction);

// Bond type for neighbours of the given kinds: along a fibre row -> fibre; across two fibre
// rows -> interface (the matrix between them, transverse properties); fibre-matrix ->
// interface; matrix-matrix -> matrix.
BondType bondTypeFor(ParticleKind a, ParticleKind b, bool along_row);

// The discs along each side with lattice neighbours missing across it (absorbing_boundary.h):
// bottom (y = 0), ahead (x = width) and behind (x = -floor_behind).
struct LatticeSides {
  BoundarySide bottom, ahead, behind;
};

// Appends the lattice's particles and bonds to `world` (which may already hold others) and
// clamps the bands of its clamped sides; returns its sides.
LatticeSides buildLattice(const LatticeSpec& spec, World& world);

}  // namespace chipdem
