#pragma once
// Virtual material tests on the same bonded lattice the cutting scenes use: longitudinal
// tension and compression (fibres along the load), transverse tension and compression (fibres
// across it) and in-plane shear (fibres along the shear direction). Grips are clamped bands under prescribed motion; the
// specimen starts with the affine velocity field of the grips' motion (no start-up wave); the
// stress is the mean of the two grips' reactions over the specimen's section (the mean cancels
// the drag of the mass-proportional damping, which loads the grips in opposite senses).
#include <array>
#include <string>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace chipdem {

enum class VirtualTestKind {
  LongitudinalTension, TransverseTension, InPlaneShear, LongitudinalCompression, TransverseCompression
};
inline bool isCompression(VirtualTestKind k) {
  return k == VirtualTestKind::LongitudinalCompression || k == VirtualTestKind::TransverseCompression;
}
const char* virtualTestName(VirtualTestKind k);  // "longitudinal-tension", ...

struct VirtualTestOptions {
  int discs_along = 30;   // specimen length in disc diameters (load direction)
  int discs_across = 20;  // specimen height in disc diameters
  int grip_discs = 2;     // grip band thickness in disc diameters
  // Loading rate: strain added per elastic wave transit of the gauge (quasi-static well below
  // the failure strain per transit; docs/calibration.md shows the rate study).
  double strain_per_transit = 1e-3;
  // The test ends at this strain: 5 % is the cap of the shear strength in ASTM D3518 (the
  // in-plane shear response of a UD ply is taken no further); tension fails far below it.
  double max_strain = 0.05;
  // A fall of the stress below (1 - drop_fraction) of the peak so far is the first failure of
  // the load path: the strength is that peak, and the test ends there.
  double drop_fraction = 0.1;
  // In-plane shear: the moving grip free across the specimen (zero normal stress), or held.
  bool shear_grip_free_across = true;
  // Mass-proportional damping as a ratio of critical damping of the specimen's lowest mode, 1.
  double lowest_mode_damping_ratio = 0.025;
};

struct StressStrainCurve {
  VirtualTestKind kind;
  // Engineering strain (shear: engineering shear strain) and the mean grip reaction over the
  // section, both positive in the test's own sense (compression positive in compression).
  std::vector<double> strain;
  std::vector<double> stress_MPa;
  std::vector<double> broken_share;  // share of the specimen's bonds broken so far
  double modulus_GPa = 0;            // least-squares slope over the standards' chord (initialModulus)
  // Peak stress before the first load drop of more than `drop_fraction`, within `max_strain`.
  double strength_MPa = 0;
  double strain_at_peak = 0;
  bool failed = false;  // a load drop was seen (else strength is the stress at max_strain)
  std::array<long, 3> broken_by_type{};  // bonds broken by the end, by BondType (diagnostic)
  long particles = 0;
  long steps = 0;
};

// Runs one test with the material (specimen densities, bonds, contacts, numerics) of `scene`.
StressStrainCurve runVirtualTest(const SceneSpec& scene, VirtualTestKind kind,
                                 const VirtualTestOptions& options = {});

}  // namespace chipdem
