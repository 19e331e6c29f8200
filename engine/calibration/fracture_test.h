#pragma once
// Virtual fracture tests on the same bonded lattice as the strength tests (fibres along x), with
// a pre-crack along the fibres on the mid-plane:
//  - double cantilever beam (mode I): the two arms' ends at the cracked end pulled apart;
//  - end-notched flexure (mode II): three-point bending on two supports with the load at
//    mid-span, the pre-crack reaching from one end towards it.
// G is measured, not read back from the inputs: the energy the crack took is the work the
// grips did less what the specimen stores (bonds, contacts, motion) and what damping and
// friction dissipated, all from the mechanical state; the crack area is the advance of its tip
// (the furthest broken bond between the arms) times the thickness. G is the least-squares slope
// of that energy against the area over the propagation; the R-curve is the same energy over the
// area, sample by sample.
#include <string>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace chipdem {

enum class FractureTestKind { DoubleCantileverBeam, EndNotchedFlexure };
const char* fractureTestName(FractureTestKind k);  // "double-cantilever-beam", "end-notched-flexure"

struct FractureTestOptions {
  int discs_along = 80;    // specimen length, disc diameters
  int arm_discs = 8;       // each arm's height, disc diameters (the specimen is twice that)
  int precrack_discs = 20;  // DCB pre-crack from the loaded end, disc diameters (ENF: 0.7 of the half-span)
  // Grip (and support) opening speed over the bar wave speed across the fibres, 1: slow enough
  // that the arms bend quasi-statically (the crack's own speed is the material's).
  double speed_over_wave_speed = 2e-4;
  double lowest_mode_damping_ratio = 0.025;  // mass-proportional, as in the strength tests
  // The test ends when the crack has run this share of the ligament ahead of the pre-crack
  // (DCB) or reached the load point (ENF), when the load falls below a twentieth of its peak, or
  // at the most steps.
  double crack_run_share = 0.6;
  long max_steps = 4000000;
};

struct FractureCurve {
  FractureTestKind kind;
  std::vector<double> displacement_um;  // opening of the grips (DCB), load-point deflection (ENF)
  std::vector<double> load_N_per_mm;    // grip force per width
  std::vector<double> crack_advance_um;
  std::vector<double> fracture_energy_J_per_m2;  // the R-curve: energy taken over area so far
  double G_J_per_m2 = 0;  // slope over the propagation
  double peak_load_N_per_mm = 0;
  long bonds_broken = 0, particles = 0, steps = 0;
  bool propagated = false;  // the crack ran at least a quarter of the way
};

FractureCurve runFractureTest(const SceneSpec& scene, FractureTestKind kind,
                              const FractureTestOptions& options = {});

}  // namespace chipdem
