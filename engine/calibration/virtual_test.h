#pragma once
// Virtual material tests on the same bonded lattice the cutting scenes use: longitudinal
// tension (fibres along the load), transverse tension (fibres across it) and in-plane shear
// (fibres along the shear direction). Grips are clamped bands under prescribed motion; the
// stress is the grip's reaction over the specimen's section.
#include <string>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace chipdem {

enum class VirtualTestKind { LongitudinalTension, TransverseTension, InPlaneShear };
const char* virtualTestName(VirtualTestKind k);  // "longitudinal-tension", ...

struct VirtualTestOptions {
  int discs_along = 36;          // specimen length in disc diameters (load direction)
  int discs_across = 24;         // specimen height in disc diameters
  int grip_discs = 2;            // grip band thickness in disc diameters
  double loading_transits = 60;  // loading time to `max_strain` in elastic wave transits
  double max_strain = 0.04;      // stop here if nothing failed before
};

struct StressStrainCurve {
  VirtualTestKind kind;
  std::vector<double> strain;      // engineering strain (shear: engineering shear strain)
  std::vector<double> stress_MPa;  // grip reaction / section
  std::vector<double> broken_share;  // share of the specimen's bonds broken so far
  double modulus_GPa = 0;          // secant slope up to 30 % of the peak
  // Peak stress until a tenth of the bonds has broken. Caveat: in shear, a broken lattice can
  // lock (crack-face contacts) and carry more than its first failure stress.
  double strength_MPa = 0;
  double strain_at_peak = 0;
  long particles = 0;
};

// Runs one test with the material (specimen densities, bonds, contacts, numerics) of `scene`.
StressStrainCurve runVirtualTest(const SceneSpec& scene, VirtualTestKind kind,
                                 const VirtualTestOptions& options = {});

}  // namespace chipdem
