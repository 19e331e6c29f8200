#pragma once
// Fits the bond parameters so the virtual material tests reproduce a target lamina.
#include <functional>
#include <string>
#include <vector>

#include "engine/calibration/virtual_test.h"

namespace chipdem {

struct MaterialTargets {
  double E1_GPa = 135, E2_GPa = 9, XT_MPa = 1860, YT_MPa = 76, S12_MPa = 85;
  double tolerance = 0.05;  // relative, each property
};

struct MaterialMeasures {
  double E1_GPa = 0, E2_GPa = 0, G12_GPa = 0, XT_MPa = 0, YT_MPa = 0, S12_MPa = 0;
  std::vector<StressStrainCurve> curves;  // longitudinal, transverse, shear
  // Largest relative deviation from the targets over the five fitted properties.
  double worstError(const MaterialTargets& t) const;
};

MaterialMeasures measureMaterial(const SceneSpec& scene, const VirtualTestOptions& options = {});

struct CalibrationStep {
  int iteration;
  BondsSpec bonds;
  MaterialMeasures measures;
};

struct CalibrationResult {
  SceneSpec scene;  // with the fitted bonds
  MaterialMeasures measures;
  std::vector<CalibrationStep> history;
  bool converged = false;
};

// Fixed-point iteration: each fitted parameter is scaled by the ratio of its target property
// to the measured one (stiffnesses and strengths are close to proportional to the bond
// parameters they are paired with): fibre E -> E1, interface E -> E2, fibre strength -> XT,
// interface tensile strength -> YT, interface beam width -> S12 / YT.
CalibrationResult calibrateMaterial(const SceneSpec& start, const MaterialTargets& targets,
                                    const VirtualTestOptions& options, int max_iterations,
                                    const std::function<void(const CalibrationStep&)>& log = {});

// The bonds section of a scene file, e.g. for share/materials/.
std::string materialPresetToml(const SceneSpec& scene, const MaterialMeasures& m,
                               const MaterialTargets& t);

}  // namespace chipdem
