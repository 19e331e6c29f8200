#pragma once
// A deterministic, synthetic mid-cut state built in code (no file, no engine): a hexagonally
// packed UD workpiece with fibre/matrix stripes, a chip curling up the rake face, damage,
// velocity and stress fields, a tool outline and the bond network (lattice rows along the fibres,
// fibre, matrix and interface bonds as the engine lays them; those between damaged discs broken
// by the frame's time). Used by the
// image-regression tests, the benchmark and for trying colour modes without a run.
#include "engine/io/run_reader.h"

namespace chipdem::render {

struct SyntheticCutOptions {
  double disc_diameter_um = 5.0;
  double workpiece_width_um = 500.0;
  double workpiece_height_um = 150.0;
  double depth_of_cut_um = 40.0;
  double tool_x_um = 200.0;  // tool reference point (its lowest point) x
  double fibre_orientation_deg = 45.0;
  double rake_angle_deg = 10.0;
  double clearance_angle_deg = 7.0;
  double cutting_speed_m_per_s = 2.0;
  // Workpiece size for about n discs at the given disc diameter (keeps the 10:3 aspect).
  static SyntheticCutOptions forParticleCount(std::size_t n, double disc_diameter_um = 7.0);
};

struct SyntheticRun {
  io::RunStatic run;
  io::FrameState frame;
  io::BondTable bonds;
};

SyntheticRun makeSyntheticCut(const SyntheticCutOptions& options = {});

}  // namespace chipdem::render
