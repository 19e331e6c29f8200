#pragma once
// UD-CFRP specimen: a triangular lattice of discs with one lattice direction along the fibre
// axis, rows alternating fibre/matrix to give V_f, clipped to the workpiece rectangle, bonded
// to lattice neighbours, with clamped bands at the bottom and at the far end.
#include "engine/run/world.h"

namespace chipdem {

struct LatticeSpec {
  double disc_diameter = 0;          // m
  double fibre_orientation_rad = 0;  // angle from +x to the fibre axis
  double fibre_volume_fraction = 0.6;
  double width = 0, height = 0;      // workpiece [0, width] x [0, height], m
  double floor_behind = 0;           // m: floor [-floor_behind, 0] x [0, floor_height] as well
  double floor_height = 0;           // m: the machined surface
  // m: the free surface rises from the machined surface at x = 0 to the full height at x =
  // entry_ramp (0: a vertical front face), so that the tool enters the depth of cut gradually.
  double entry_ramp = 0;
  double clamp_band = 0;             // m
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

// Appends the lattice's particles and bonds to `world` (which may already hold others).
void buildLattice(const LatticeSpec& spec, World& world);

}  // namespace chipdem
