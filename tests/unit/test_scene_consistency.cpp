// Combinations of keys that are each valid but do not make a scene together.
#include <gtest/gtest.h>

#include "engine/scene/scene_validation.h"
#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

TEST(SceneConsistency, VanishingWedgeNamesBothAnglesAndTheLastOneSet) {
  const std::string message =
      loadFileError("wedge.toml", "[tool]\nrake_angle_deg = 50\nclearance_angle_deg = 40\n");
  EXPECT_CONTAINS(message, "wedge.toml:3:23");  // the later of the two keys
  EXPECT_CONTAINS(message, "tool.rake_angle_deg = 50 (set at");
  EXPECT_CONTAINS(message, "wedge.toml:2:18");
  EXPECT_CONTAINS(message, "tool.clearance_angle_deg = 40");
  EXPECT_CONTAINS(message, "< 90");
}

TEST(SceneConsistency, WedgeJustBelowNinetyDegreesIsFine) {
  EXPECT_NO_THROW(loadScene(fromSets({"tool.rake_angle_deg=50", "tool.clearance_angle_deg=39.9"})));
}

TEST(SceneConsistency, LastKeySetByOverrideIsTheReportedLocation) {
  const std::string message =
      loadFileError("wedge2.toml", "[tool]\nrake_angle_deg = 50\n", {"tool.clearance_angle_deg=45"});
  EXPECT_EQ(message.rfind("--set 'tool.clearance_angle_deg=45'", 0), 0u) << message;
  EXPECT_CONTAINS(message, "wedge2.toml:2:18");
}

TEST(SceneConsistency, DepthOfCutBelowOneDisc) {
  // Default discs are 7 um; 0.005 mm = 5 um.
  const std::string message = loadError(fromSets({"cut.depth_of_cut_mm=0.005", "tool.edge_radius_um=1"}));
  EXPECT_CONTAINS(message, "cut.depth_of_cut_mm = 0.005");
  EXPECT_CONTAINS(message, "specimen.disc_diameter_um = 7");
  EXPECT_CONTAINS(message, "one disc diameter");
}

TEST(SceneConsistency, EdgeRadiusLargerThanDepthOfCut) {
  const std::string message = loadFileError("edge.toml", "[tool]\nedge_radius_um = 60\n");
  EXPECT_CONTAINS(message, "edge.toml:2:18");
  EXPECT_CONTAINS(message, "tool.edge_radius_um = 60");
  EXPECT_CONTAINS(message, "cut.depth_of_cut_mm = 0.05");
  EXPECT_CONTAINS(message, "50 um");
}

TEST(SceneConsistency, EdgeRadiusEqualToDepthOfCutIsFine) {
  EXPECT_NO_THROW(loadScene(fromSets({"tool.edge_radius_um=50"})));
}

TEST(SceneConsistency, ForceSamplesRarerThanFrames) {
  const std::string message = loadError(fromSets({"output.force_sample_interval_us=0.6"}));
  EXPECT_CONTAINS(message, "output.force_sample_interval_us = 0.6");
  EXPECT_CONTAINS(message, "output.frame_interval_us = 0.5");
  EXPECT_CONTAINS(message, "--set 'output.force_sample_interval_us=0.6'");
}

TEST(SceneConsistency, ClampBandNarrowerThanOneDisc) {
  const std::string message = loadError(fromSets({"specimen.clamp_band_um=6"}));
  EXPECT_CONTAINS(message, "specimen.clamp_band_um = 6");
  EXPECT_CONTAINS(message, "specimen.disc_diameter_um = 7");
}

TEST(SceneConsistency, ClampBandTooNarrowForTheCoarsePresetDiscs) {
  SceneSources sources = fromSets({"specimen.clamp_band_um=20"});
  sources.preset = "preview";  // 14 um discs: 20 um is fine
  EXPECT_NO_THROW(loadScene(sources));
  sources.overrides = {"specimen.clamp_band_um=13"};
  EXPECT_CONTAINS(loadError(sources), "specimen.disc_diameter_um = 14 (set at preset 'preview'");
}

TEST(SceneConsistency, EverySideFreeHoldsNothing) {
  const std::string message = loadError(fromSets({"specimen.bottom_boundary=free", "specimen.ahead_boundary=free"}));
  EXPECT_CONTAINS(message, "specimen.bottom_boundary = \"free\"");
  EXPECT_CONTAINS(message, "specimen.behind_boundary = \"free\"");
  EXPECT_CONTAINS(message, "nothing holds the workpiece");
  EXPECT_NO_THROW(loadScene(fromSets({"specimen.bottom_boundary=absorbing", "specimen.ahead_boundary=free"})));
}

TEST(SceneConsistency, UnknownSideKindNamesTheChoices) {
  const std::string message = loadError(fromSets({"specimen.bottom_boundary=sponge"}));
  EXPECT_CONTAINS(message, "specimen.bottom_boundary");
  EXPECT_CONTAINS(message, "absorbing");
}

TEST(SceneConsistency, RakeFaceShorterThanDepthOfCut) {
  const std::string message = loadError(fromSets({"tool.rake_face_length_mm=0.04"}));
  EXPECT_CONTAINS(message, "tool.rake_face_length_mm = 0.04");
  EXPECT_CONTAINS(message, "cut.depth_of_cut_mm = 0.05");
}

TEST(SceneConsistency, SteadyStateFractionRange) {
  EXPECT_NO_THROW(loadScene(fromSets({"probes.steady_state_start_fraction=0.95"})));
  EXPECT_NO_THROW(loadScene(fromSets({"probes.steady_state_start_fraction=0"})));
  const std::string message = loadError(fromSets({"probes.steady_state_start_fraction=0.96"}));
  EXPECT_CONTAINS(message, "probes.steady_state_start_fraction = 0.96");
  EXPECT_CONTAINS(message, "[0, 0.95]");
}

TEST(SceneConsistency, ValidateSceneChecksASpecBuiltInCode) {
  SceneSpec spec = loadScene({});
  EXPECT_NO_THROW(validateScene(spec));
  spec.tool.rake_angle_deg = 85;
  EXPECT_THROW(validateScene(spec), SceneError);
  spec.tool.rake_angle_deg = 55;
  spec.tool.clearance_angle_deg = 40;
  try {
    validateScene(spec);
    FAIL() << "expected the wedge rule to fire";
  } catch (const SceneError& error) {
    EXPECT_CONTAINS(error.what(), "tool.clearance_angle_deg = 40");
  }
}

TEST(SceneConsistency, BondTooSoftForItsCompressiveStrength) {
  // 250 MPa on 0.23 GPa: the matrix bond fails in compression at a strain of 1.087, its discs
  // 2.17 radii into one another, far beyond the 0.5-radius overlap bound.
  const std::string message = loadError(fromSets({"bonds.matrix.youngs_modulus_GPa=0.23"}));
  EXPECT_CONTAINS(message, "bonds.matrix.compressive_strength_MPa = 250");
  EXPECT_CONTAINS(message, "bonds.matrix.youngs_modulus_GPa = 0.23");
  EXPECT_CONTAINS(message, "numerics.max_overlap_fraction = 0.5");
  EXPECT_CONTAINS(message, "--set 'bonds.matrix.youngs_modulus_GPa=0.23'");
  EXPECT_CONTAINS(message, "overlap by 2.17");
}

TEST(SceneConsistency, BondFailingInCompressionAtTheOverlapBoundIsFine) {
  // Strain 0.25 = max_overlap_fraction / 2 exactly.
  EXPECT_NO_THROW(loadScene(fromSets({"bonds.matrix.youngs_modulus_GPa=1", "bonds.matrix.compressive_strength_MPa=250"})));
}

TEST(SceneConsistency, EveryRuleSoftensInMixedMode) {
  EXPECT_NO_THROW(loadScene(fromSets({"bonds.matrix.failure_rule=hashin-matrix",
                                      "bonds.matrix.fracture_energy_mode_I_J_per_m2=250",
                                      "bonds.matrix.fracture_energy_mode_II_J_per_m2=800",
                                      "bonds.matrix.mixed_mode_exponent=2.3",
                                      "bonds.fibre.failure_rule=bond-stress",
                                      "bonds.fibre.crushing_fracture_energy_J_per_m2=300"})));
}

TEST(SceneConsistency, CrushingEnergyTooLargeForTheOverlapBound) {
  // 2 G / sigma_C = 2 * 1000 / 250e6 = 8 um of overlap at 7 um discs: 2.29 radii, beyond 0.5.
  const std::string message = loadError(fromSets({"bonds.matrix.crushing_fracture_energy_J_per_m2=1000"}));
  EXPECT_CONTAINS(message, "bonds.matrix.crushing_fracture_energy_J_per_m2 = 1000");
  EXPECT_CONTAINS(message, "bonds.matrix.compressive_strength_MPa = 250");
  EXPECT_CONTAINS(message, "2.29 radii");
  EXPECT_CONTAINS(message, "at most 219 J/m^2");  // 0.5 * 0.5 * 3.5e-6 * 250e6
}

TEST(SceneConsistency, NegativeFractureEnergyNamesItsRange) {
  const std::string message = loadError(fromSets({"bonds.interface.fracture_energy_mode_II_J_per_m2=-5"}));
  EXPECT_CONTAINS(message, "bonds.interface.fracture_energy_mode_II_J_per_m2");
  EXPECT_CONTAINS(message, "-5");
  EXPECT_CONTAINS(message, "[0, 1e+06]");
}

TEST(SceneConsistency, MixedModeExponentOutOfRange) {
  const std::string message = loadError(fromSets({"bonds.matrix.mixed_mode_exponent=0"}));
  EXPECT_CONTAINS(message, "bonds.matrix.mixed_mode_exponent");
  EXPECT_CONTAINS(message, "[0.5, 5]");
}

TEST(SceneConsistency, UnknownFailureRuleListsTheRules) {
  const std::string message = loadError(fromSets({"bonds.matrix.failure_rule=tsai-wu"}));
  EXPECT_CONTAINS(message, "bonds.matrix.failure_rule");
  EXPECT_CONTAINS(message, "tsai-wu");
  EXPECT_CONTAINS(message, "\"bond-stress\"");
  EXPECT_CONTAINS(message, "\"hashin-matrix\"");
}
