#pragma once
// Fits the bond parameters so the virtual material tests reproduce a target lamina.
#include <functional>
#include <string>
#include <vector>

#include "engine/calibration/virtual_test.h"

namespace chipdem {

// A property is on target within `tolerance` of its value, or anywhere inside its range
// where the data give one (E2 8-10 GPa, S12 70-100 MPa; shared/notes/material-data.md).
struct PropertyTarget {
  double value, low, high;
  double error(double measured, double tolerance) const;  // 0 when on target
};
struct MaterialTargets {
  PropertyTarget E1_GPa{135, 135, 135}, E2_GPa{9, 8, 10}, XT_MPa{1860, 1860, 1860},
      YT_MPa{76, 76, 76}, S12_MPa{85, 70, 100};
  double tolerance = 0.05;  // relative
};

struct MaterialMeasures {
  double E1_GPa = 0, E2_GPa = 0, G12_GPa = 0, XT_MPa = 0, YT_MPa = 0, S12_MPa = 0;
  std::vector<StressStrainCurve> curves;  // longitudinal, transverse, shear
  // Largest relative distance outside the targets over the five fitted properties (0: all met).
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
// parameters they are paired with): fibre E -> E1, interface E -> E2, fibre strengths -> XT,
// interface strengths -> YT; interface shear strength and beam width -> S12 when outside its
// range.
CalibrationResult calibrateMaterial(const SceneSpec& start, const MaterialTargets& targets,
                                    const VirtualTestOptions& options, int max_iterations,
                                    const std::function<void(const CalibrationStep&)>& log = {});

// The bonds section of a scene file, e.g. for share/materials/.
std::string materialPresetToml(const SceneSpec& scene, const MaterialMeasures& m,
                               const MaterialTargets& t);

}  // namespace chipdem
