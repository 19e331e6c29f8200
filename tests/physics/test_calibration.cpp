// The committed material presets against the targets they were fitted to, and the fit's
// convergence from a start far from the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "engine/calibration/calibration.h"
#include "engine/calibration/fracture_test.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

// The cutting scene of the default resolution with its material preset (t300-epoxy-d7um).
SceneSpec calibratedScene() {
  SceneSources src;
  src.overrides = {"material=t300-epoxy"};
  return loadScene(src);
}

// Within the targets' 5 % (or inside the data's range): docs/calibration.md.
void expectOnTarget(double measured, const PropertyTarget& p, const char* name) {
  const MaterialTargets t;
  EXPECT_EQ(p.error(measured, t.tolerance), 0) << name << " = " << measured << ", target " << p.value;
}

TEST(CalibratedPreset, LongitudinalTensionGivesE1AndXT) {
  const StressStrainCurve c = runVirtualTest(calibratedScene(), VirtualTestKind::LongitudinalTension);
  const MaterialTargets t;
  expectOnTarget(c.modulus_GPa, t.E1_GPa, "E1 GPa");
  expectOnTarget(c.strength_MPa, t.XT_MPa, "X_T MPa");
}

TEST(CalibratedPreset, TransverseTensionGivesE2AndYT) {
  const StressStrainCurve c = runVirtualTest(calibratedScene(), VirtualTestKind::TransverseTension);
  const MaterialTargets t;
  expectOnTarget(c.modulus_GPa, t.E2_GPa, "E2 GPa");
  expectOnTarget(c.strength_MPa, t.YT_MPa, "Y_T MPa");
}

TEST(CalibratedPreset, InPlaneShearGivesG12AndS12) {
  const StressStrainCurve c = runVirtualTest(calibratedScene(), VirtualTestKind::InPlaneShear);
  const MaterialTargets t;
  expectOnTarget(c.modulus_GPa, t.G12_GPa, "G12 GPa");
  // S12 within 5 % of the data's 70-100 MPa: with softening bonds the curve bends over past the
  // interface's strength and S12 is its stress at ASTM D3518's 5 % cap, on a plateau (the last
  // tenth of the strain adds less than 5 %).
  expectOnTarget(c.strength_MPa, t.S12_MPa, "S12 MPa");
  const std::size_t n = c.stress_MPa.size();
  ASSERT_GT(n, 10u);
  EXPECT_LT(c.stress_MPa[n - 1] - c.stress_MPa[n - 1 - n / 10], 0.05 * c.stress_MPa[n - 1]);
}

TEST(CalibratedPreset, LongitudinalCompressionGivesXC) {
  const StressStrainCurve c = runVirtualTest(calibratedScene(), VirtualTestKind::LongitudinalCompression);
  const MaterialTargets t;
  expectOnTarget(c.strength_MPa, t.XC_MPa, "X_C MPa");
  expectOnTarget(c.modulus_GPa, t.E1_GPa, "E1 in compression GPa");
  EXPECT_TRUE(c.failed);  // the fibres crush: a load drop
}

SceneSpec previewScene() {
  SceneSources src;
  src.overrides = {"preset=preview", "material=t300-epoxy"};
  return loadScene(src);
}

// The DCB of `chipdem calibrate` on the 14 um preset: mode I's cohesive zone is short enough
// for its 80 x 16-disc specimen (docs/calibration.md, "Specimen size against the cohesive zone").
TEST(CalibratedPreset, DoubleCantileverBeamGivesGIcAt14um) {
  const SceneSpec scene = previewScene();
  ASSERT_EQ(scene.specimen.disc_diameter_um, 14);
  const FractureCurve c = runFractureTest(scene, FractureTestKind::DoubleCantileverBeam);
  EXPECT_TRUE(c.propagated);
  expectOnTarget(c.G_J_per_m2, MaterialTargets{}.GIc_J_per_m2, "G_Ic J/m^2");
}

// Both fracture tests in a specimen longer than mode II's cohesive zone (240 x 40 discs, 3.4 x
// 0.56 mm at 14 um): G_Ic and G_IIc within their targets. About an hour on 2 cores, so it runs
// only with CHIPDEM_SLOW_TESTS=1 (`ctest -L slow`).
TEST(CalibratedPreset, FractureTestsLongerThanTheCohesiveZoneGiveGIcAndGIIcAt14um) {
  if (!std::getenv("CHIPDEM_SLOW_TESTS")) GTEST_SKIP() << "slow: set CHIPDEM_SLOW_TESTS=1";
  FractureTestOptions large;
  large.discs_along = 240;
  large.arm_discs = 20;
  MaterialMeasures m;
  measureFracture(previewScene(), large, m);
  const MaterialTargets t;
  for (const FractureCurve& c : m.fracture_curves) EXPECT_TRUE(c.propagated) << fractureTestName(c.kind);
  expectOnTarget(m.GIc_J_per_m2, t.GIc_J_per_m2, "G_Ic J/m^2");
  expectOnTarget(m.GIIc_J_per_m2, t.GIIc_J_per_m2, "G_IIc J/m^2");
}

VirtualTestOptions smallSpecimen() {
  VirtualTestOptions o;
  o.discs_along = 20;
  o.discs_across = 14;
  o.strain_per_transit = 6e-3;
  return o;
}

// 20 x 14 discs: on 14 x 10 the interface bonds crushing at the grips drop the shear load at
// 54.5 MPa, below S12's range, whatever the parameters (docs/calibration.md). Converges in 5
// iterations (6 s on the shared 2-core machine).
TEST(Calibration, ConvergesFromAStartFarFromTheAnswer) {
  // Every fitted parameter a factor 3 off the calibrated value (the width a third, the others
  // three times): beyond what one bounded step (a factor 2) can correct, with the couplings
  // (width -> E2 and Y_T, moduli -> failure strains) far from their values at the answer.
  // Brittle matrix and interface (the convergence of the strength fit: the fracture energies are
  // fitted after it, calibrateFracture; on this small specimen softening bonds' process zones
  // span the gauge).
  SceneSpec start = calibratedScene();
  for (BondTypeSpec* b : {&start.bonds.matrix, &start.bonds.interface})
    b->fracture_energy_mode_I_J_per_m2 = b->fracture_energy_mode_II_J_per_m2 = 0;
  start.bonds.fibre.youngs_modulus_GPa *= 3;
  start.bonds.interface.youngs_modulus_GPa *= 3;
  start.bonds.interface.beam_width_ratio /= 3;
  start.bonds.fibre.tensile_strength_MPa *= 3;
  start.bonds.fibre.compressive_strength_MPa /= 3;
  start.bonds.interface.transverse_strength_MPa *= 3;
  start.bonds.interface.in_plane_shear_strength_MPa /= 3;
  const MaterialTargets targets;
  std::string history;
  const CalibrationResult r = calibrateMaterial(start, targets, smallSpecimen(), 10, targets.tolerance,
                                                [&](const CalibrationStep& s) {
                                                  const MaterialMeasures& m = s.measures;
                                                  history += "\n" + std::to_string(s.iteration) + ": E1 " +
                                                             std::to_string(m.E1_GPa) + " E2 " + std::to_string(m.E2_GPa) +
                                                             " G12 " + std::to_string(m.G12_GPa) + " XT " +
                                                             std::to_string(m.XT_MPa) + " YT " + std::to_string(m.YT_MPa) + " S12 " + std::to_string(m.S12_MPa) +
                                                             " XC " + std::to_string(m.XC_MPa);
                                                });
  EXPECT_TRUE(r.converged) << "worst error " << r.measures.worstError(targets) << history;
  EXPECT_EQ(r.measures.worstError(targets), 0);
}

}  // namespace
}  // namespace chipdem
