#pragma once
// The rectangle of cutting lattice that the virtual material and fracture tests load: the
// scene's discs, fibre share, densities (mass scaling included) and bonds, one disc thick.
#include "engine/cutting/cutting_setup.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {

// width x height, m, fibres at fibre_orientation_rad from +x; no clamped band.
inline void buildTestSpecimen(const SceneSpec& scene, double width, double height, double fibre_orientation_rad,
                              World& w) {
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  LatticeSpec lattice;
  lattice.disc_diameter = d;
  lattice.fibre_orientation_rad = fibre_orientation_rad;
  lattice.fibre_volume_fraction = scene.specimen.fibre_volume_fraction;
  lattice.width = width;
  lattice.height = height;
  lattice.clamp_band = 0;
  lattice.fibre_density = scene.specimen.fibre_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  lattice.matrix_density = scene.specimen.matrix_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  lattice.thickness = d;
  w.thickness = d;
  buildLattice(lattice, w);
  applyMaterial(scene, w);
}

}  // namespace chipdem
