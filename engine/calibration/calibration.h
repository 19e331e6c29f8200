#pragma once
// Fits the bond parameters so the virtual material tests reproduce a target lamina.
#include <functional>
#include <string>
#include <vector>

#include "engine/calibration/fracture_test.h"
#include "engine/calibration/virtual_test.h"

namespace chipdem {

// A property is on target within `tolerance` of its value, or anywhere inside its range
// where the data give one (E2 8-10 GPa, G12 4.5-5.5, S12 70-100 MPa; shared/notes/material-data.md).
struct PropertyTarget {
  double value, low, high;
  double error(double measured, double tolerance) const;  // 0 when on target
};
struct MaterialTargets {
  PropertyTarget E1_GPa{135, 135, 135}, E2_GPa{9, 8, 10}, G12_GPa{5, 4.5, 5.5},
      XT_MPa{1860, 1860, 1860}, YT_MPa{76, 76, 76}, S12_MPa{85, 70, 100}, XC_MPa{1470, 1470, 1470},
      GIc_J_per_m2{250, 200, 300}, GIIc_J_per_m2{800, 600, 1000};
  double tolerance = 0.05;  // relative
};

struct MaterialMeasures {
  double E1_GPa = 0, E2_GPa = 0, G12_GPa = 0, XT_MPa = 0, YT_MPa = 0, S12_MPa = 0;
  double XC_MPa = 0;  // longitudinal compression
  double YC_MPa = 0;  // transverse compression (measured, no target)
  // Longitudinal and transverse tension, in-plane shear, longitudinal and transverse compression.
  std::vector<StressStrainCurve> curves;
  // The fracture tests (measureFracture): G_Ic from the DCB, G_IIc from the ENF.
  double GIc_J_per_m2 = 0, GIIc_J_per_m2 = 0;
  std::vector<FractureCurve> fracture_curves;
  // Largest relative distance outside the targets over the properties measured (0: all met).
  double worstError(const MaterialTargets& t) const;
};

MaterialMeasures measureMaterial(const SceneSpec& scene, const VirtualTestOptions& options = {});
// Runs the DCB and ENF tests into m.
void measureFracture(const SceneSpec& scene, const FractureTestOptions& options, MaterialMeasures& m);

// The fitted parameters, one per fitted property: fibre E -> E1, interface E -> E2,
// interface beam width -> G12, fibre tensile strength -> X_T, fibre compressive strength ->
// X_C, and
// - interface failure_rule "hashin-matrix": its transverse strength -> Y_T, its in-plane shear
//   strength -> S12 (7 parameters); matrix bonds on hashin-matrix take the same two strengths;
// - "bond-stress": its tensile strength -> Y_T; S12 is not fitted (the lattice ties it to Y_T,
//   docs/calibration.md) (6 parameters).
// The bond-stress shear strengths follow their bond type's tensile strength at the start's
// ratio; the matrix bonds keep the epoxy's own values, matrix and interface their compressive
// strengths. The fracture energies are fitted after (calibrateFracture).
int fittedParameterCount(const BondsSpec& b);

struct CalibrationStep {
  int iteration;  // 0: the start; Jacobian probes are not steps
  BondsSpec bonds;
  MaterialMeasures measures;
};

struct CalibrationResult {
  SceneSpec scene;  // with the fitted bonds
  MaterialMeasures measures;
  std::vector<CalibrationStep> history;
  int measurements = 0;  // virtual test triples run, Jacobian probes included
  bool converged = false;
};

// Quasi-Newton (Broyden) in log-parameter / log-property space, where the properties are
// nearly linear (stiffnesses and strengths scale as powers of the bond parameters): the
// Jacobian is probed by finite differences at the start, then updated from each step; every
// step is bounded to a factor 2 per parameter. Converges when every fitted property is within
// `fit_tolerance` (relative, tighter than the targets' tolerance so the result holds with
// margin).
CalibrationResult calibrateMaterial(const SceneSpec& start, const MaterialTargets& targets,
                                    const VirtualTestOptions& options, int max_iterations,
                                    double fit_tolerance = 0.02,
                                    const std::function<void(const CalibrationStep&)>& log = {});

// The matrix and interface bonds' mode-I and mode-II fracture energies scaled until the DCB and
// ENF tests meet G_Ic and G_IIc (the lattice's G is close to proportional to them), with the
// strength fit run again after each change (softening moves Y_T and S12). At most
// `max_rounds` rounds; `result` holds the strength fit to start from and is updated.
void calibrateFracture(CalibrationResult& result, const MaterialTargets& targets, const VirtualTestOptions& options,
                       const FractureTestOptions& fracture, int max_iterations, int max_rounds,
                       double fit_tolerance, const std::function<void(const CalibrationStep&)>& log = {});

// The properties against their targets, as JSON (report.json): each with measured,
// target_min, target_max and unit; Y_C measured only.
std::string calibrationReportJson(const SceneSpec& scene, const MaterialMeasures& m, const MaterialTargets& t,
                                  bool converged);

// A material preset file (share/materials/): a header with the measured properties, then the
// bonds section of a scene file.
std::string materialPresetToml(const SceneSpec& scene, const MaterialMeasures& m,
                               const MaterialTargets& t, int iterations);

}  // namespace chipdem
