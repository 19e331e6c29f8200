// The DCB virtual test recovers the fracture energy of a lattice whose crack-plane bonds have a
// known, mode-independent energy: G_lattice = (bonds across the plane per length) x G_bond x
// beam width, within 10 %; the ENF test takes at least that (its shear damage spreads over
// several rows above and below the plane: docs/calibration.md, "Fracture tests").
#include <gtest/gtest.h>

#include <cmath>

#include "engine/calibration/fracture_test.h"
#include "engine/scene/scene_loader.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

// J/m^2 in either mode (the mix does not matter): 3.6 times the interface bond's elastic energy
// at its strength at 14 um, so that it softens (lambda_f = 3.6) but its process zone stays within
// a row of the plane (at 60 J/m^2 the DCB damaged bonds six rows away and read 30 % high).
constexpr double kBondEnergy = 8;

// The 14 um preset with the interface and matrix bonds failing on their own stress, softening
// with kBondEnergy in both modes; the fibres are kept from breaking.
SceneSpec knownEnergyScene() {
  SceneSources src;
  src.overrides = {"preset=preview", "material=t300-epoxy"};
  SceneSpec s = loadScene(src);
  for (BondTypeSpec* b : {&s.bonds.interface, &s.bonds.matrix}) {
    b->failure_rule = "bond-stress";
    b->fracture_energy_mode_I_J_per_m2 = kBondEnergy;
    b->fracture_energy_mode_II_J_per_m2 = kBondEnergy;
  }
  s.bonds.fibre.tensile_strength_MPa = 1e5;
  s.bonds.fibre.shear_strength_MPa = 1e5;
  return s;
}

// Bonds across a plane between two fibre-row lattice rows, per length: two per diameter, each
// interface bond of width ratio w.
double expectedLatticeEnergy(const SceneSpec& s) {
  return 2 * kBondEnergy * s.bonds.interface.beam_width_ratio;
}

FractureTestOptions fastSpecimen() {
  FractureTestOptions o;
  o.discs_along = 60;
  o.arm_discs = 6;
  o.precrack_discs = 15;
  o.speed_over_wave_speed = 1e-3;
  return o;
}

TEST(FractureTests, DoubleCantileverBeamRecoversTheBondEnergy) {
  const SceneSpec s = knownEnergyScene();
  const FractureCurve c = runFractureTest(s, FractureTestKind::DoubleCantileverBeam, fastSpecimen());
  ASSERT_TRUE(c.propagated) << "crack advance " << c.crack_advance_um.back() << " um";
  const double expected = expectedLatticeEnergy(s);
  EXPECT_NEAR(c.G_J_per_m2, expected, 0.1 * expected);
  EXPECT_GT(c.peak_load_N_per_mm, 0);
}

TEST(FractureTests, EndNotchedFlexureRecoversTheBondEnergy) {
  const SceneSpec s = knownEnergyScene();
  const FractureCurve c = runFractureTest(s, FractureTestKind::EndNotchedFlexure, fastSpecimen());
  ASSERT_TRUE(c.propagated) << "crack advance " << c.crack_advance_um.back() << " um";
  const double expected = expectedLatticeEnergy(s);
  EXPECT_GT(c.G_J_per_m2, 0.9 * expected);
  EXPECT_LT(c.G_J_per_m2, 10 * expected);  // measured 5.2x
}

}  // namespace
}  // namespace chipdem
