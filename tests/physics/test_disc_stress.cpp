// The disc (virial) stress against the closed-form stress of a uniformly strained beam lattice,
// and the hashin-matrix failure rule at its strengths.
//
// A triangular lattice of identical beams (E, width b = beta L0, thickness t) under a uniform
// strain eps with the discs unrotated: each bond (direction e, rest length L0) carries the
// axial force EA (e.eps.e) and, from its end rotations psi = -phi with phi = e_perp.eps.e, the
// shear force 12 EI phi / L0^2. Summed over the three bond directions at 60 deg and divided by
// the cell area (sqrt(3)/2) L0^2 the stress is isotropic:
//   sigma = lambda tr(eps) I + 2 mu eps,  lambda + 2 mu = (sqrt(3)/4) E (3 beta + beta^3),
//   lambda = (sqrt(3)/4) E (beta - beta^3),  mu = (sqrt(3)/4) E (beta + beta^3).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/hashin_failure.h"
#include "engine/world/disc_stress.h"
#include "engine/integrator/simulation.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

constexpr double kD = 7e-6, kE = 10e9, kBeta = 0.5;
constexpr double kDeg = M_PI / 180;
const double kLambda = std::sqrt(3.0) / 4 * kE * (kBeta - kBeta * kBeta * kBeta);
const double kMu = std::sqrt(3.0) / 4 * kE * (kBeta + kBeta * kBeta * kBeta);

// All discs fibre (V_f = 1): bonds along a row are fibre bonds, across rows interface bonds;
// both get the same beam, so the lattice is uniform. The discs start at rest; `clamp` holds
// them (the rule ignores a clamped disc's stress, so the failure tests leave them free: in one
// step of 1e-10 s they move by ~1e-12 of the strain's displacement).
struct StrainedLattice {
  World world;
  SimulationParams params;
  Vec2 fibre;
};

BeamSection beam(FailureRule rule, double transverse_strength, double shear_strength) {
  BeamSection s;
  s.youngs_modulus = kE;
  s.width = kBeta * kD;
  s.thickness = kD;
  s.tensile_strength = s.shear_strength = s.compressive_strength = 1e15;  // never by bond stress
  s.failure_rule = rule;
  s.transverse_strength = transverse_strength;
  s.in_plane_shear_strength = shear_strength;
  return s;
}

// eps_22 (across the fibres) and gamma_12 (engineering shear) in the fibre frame.
StrainedLattice strained(double fibre_deg, double eps22, double gamma12, double Y_T = 1e15,
                         double S12 = 1e15, bool clamp = true) {
  StrainedLattice L;
  World& w = L.world;
  w.thickness = kD;
  LatticeSpec spec;
  spec.disc_diameter = kD;
  spec.fibre_orientation_rad = fibre_deg * kDeg;
  spec.fibre_volume_fraction = 1;
  spec.width = spec.height = 16 * kD;
  spec.fibre_density = spec.matrix_density = 1760;
  spec.thickness = kD;
  buildLattice(spec, w);
  w.bonds.sections[static_cast<int>(BondType::Fibre)] = beam(FailureRule::BondStress, 0, 0);
  w.bonds.sections[static_cast<int>(BondType::Interface)] = beam(FailureRule::HashinMatrix, Y_T, S12);
  w.particle_contact.normal_stiffness = 1e9 * kD;
  w.particle_contact.tangential_stiffness = 0.5e9 * kD;
  w.finaliseBonds();
  w.deriveCrackContacts();
  L.fibre = w.fibre_direction;
  const Vec2 e1 = L.fibre, e2 = perp(e1);
  // x -> x + eps x with eps = eps22 e2 e2 + gamma12/2 (e1 e2 + e2 e1), about the centre.
  const Vec2 c(8 * kD, 8 * kD);
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const Vec2 r = Vec2(w.particles.x[i], w.particles.y[i]) - c;
    const Vec2 u = eps22 * e2.dot(r) * e2 + 0.5 * gamma12 * (e2.dot(r) * e1 + e1.dot(r) * e2);
    w.particles.x[i] += u.x();
    w.particles.y[i] += u.y();
    w.particles.setClamped(i, clamp);
  }
  L.params.time_step = 1e-10;
  L.params.skin = 0.1 * kD;
  return L;
}

bool interior(const World& w, std::int32_t q) { return w.bond_offset[q + 1] - w.bond_offset[q] == 6; }

TEST(DiscStress, UniformTransverseStrainGivesTheLatticeStress) {
  // At 30 deg the fibre frame is not the lattice builder's x-y frame: the rotation is tested too.
  const double eps = 1e-5;
  StrainedLattice L = strained(30, eps, 0);
  Simulation sim(L.world, L.params);  // computes the forces and the disc stress at t = 0
  const ParticleArrays& p = L.world.particles;
  int checked = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (!interior(L.world, static_cast<std::int32_t>(q))) continue;
    const PlaneStress s = discStress(L.world, static_cast<std::int32_t>(q), -1);
    const FibreFrameStress local = inFibreFrame(s, L.fibre);
    // What the step stored for the failure rule is the same traction.
    EXPECT_NEAR(p.fibre_plane_normal_stress[q], local.transverse, 1e-9 * (kLambda + 2 * kMu) * eps) << q;
    // Tension positive; 1e-3: the geometric non-linearity at eps = 1e-5 is ~1e-5.
    EXPECT_NEAR(local.transverse, (kLambda + 2 * kMu) * eps, 1e-3 * (kLambda + 2 * kMu) * eps) << q;
    EXPECT_NEAR(local.shear, 0, 1e-3 * (kLambda + 2 * kMu) * eps) << q;
    // sigma_11 = lambda eps: the trace checks the along-fibre part.
    EXPECT_NEAR(s.xx + s.yy, (2 * kLambda + 2 * kMu) * eps, 1e-3 * (kLambda + 2 * kMu) * eps) << q;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(DiscStress, UniformShearGivesMuGamma) {
  const double gamma = 2e-5;
  StrainedLattice L = strained(30, 0, gamma);
  Simulation sim(L.world, L.params);
  const ParticleArrays& p = L.world.particles;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (!interior(L.world, static_cast<std::int32_t>(q))) continue;
    const PlaneStress s = discStress(L.world, static_cast<std::int32_t>(q), -1);
    const FibreFrameStress local = inFibreFrame(s, L.fibre);
    EXPECT_NEAR(local.shear, kMu * gamma, 1e-3 * kMu * gamma) << q;
    EXPECT_NEAR(p.fibre_plane_shear_stress[q], kMu * gamma, 1e-3 * kMu * gamma) << q;
    // Unrotated discs of a uniform lattice carry no net couple: the virial is symmetric.
    EXPECT_NEAR(s.xy, s.yx, 1e-3 * kMu * gamma) << q;
    EXPECT_NEAR(local.transverse, 0, 1e-3 * kMu * gamma) << q;
  }
}

TEST(DiscStress, CompressionIsNegative) {
  StrainedLattice L = strained(0, -1e-5, 0);
  Simulation sim(L.world, L.params);
  const ParticleArrays& p = L.world.particles;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (interior(L.world, static_cast<std::int32_t>(q))) {
      EXPECT_LT(p.fibre_plane_normal_stress[q], 0) << q;
    }
  }
}

TEST(DiscStress, NotComputedWithoutAStressRule) {
  StrainedLattice L = strained(0, 1e-5, 0);
  L.world.bonds.sections[static_cast<int>(BondType::Interface)].failure_rule = FailureRule::BondStress;
  Simulation sim(L.world, L.params);
  for (double s : L.world.particles.fibre_plane_normal_stress) ASSERT_EQ(s, 0);
}

TEST(DiscStress, OneForcesTermIsItsTensorInTheFibreFrame) {
  // The step sums each force's fibre-plane term: the rotation of r (x) f, for any fibre angle.
  const Vec2 r(0.3e-6, -1.1e-6), f(2.5e-3, 0.7e-3);
  for (double deg : {0.0, 30.0, 45.0, 90.0, 135.0}) {
    const Vec2 fibre(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
    const FibreFrameStress expected =
        inFibreFrame({r.x() * f.x(), r.y() * f.y(), r.x() * f.y(), r.y() * f.x()}, fibre);
    const FibreFrameStress term = fibrePlaneTerm(r, f, fibre);
    const double scale = r.norm() * f.norm();
    EXPECT_NEAR(term.transverse, expected.transverse, 1e-15 * scale) << deg;
    EXPECT_NEAR(term.shear, expected.shear, 1e-15 * scale) << deg;
  }
}

TEST(HashinMatrix, IndexIsOneAtEitherStrength) {
  EXPECT_DOUBLE_EQ(hashinMatrixIndex({76e6, 0}, 76e6, 85e6), 1);
  EXPECT_DOUBLE_EQ(hashinMatrixIndex({0, -85e6}, 76e6, 85e6), 1);
  EXPECT_DOUBLE_EQ(hashinMatrixIndex({-500e6, 0}, 76e6, 85e6), 0);  // compression: not this mode
  EXPECT_NEAR(hashinMatrixIndex({0.6 * 76e6, 0.8 * 85e6}, 76e6, 85e6), 1, 1e-15);
  // The frame: a stress along x is transverse to fibres along y.
  const FibreFrameStress f = inFibreFrame({50e6, 0, 0}, Vec2(0, 1));
  EXPECT_DOUBLE_EQ(f.transverse, 50e6);
  EXPECT_NEAR(f.shear, 0, 1e-9);
}

// Interface bonds between interior discs broken in the first step, and their modes.
struct Outcome {
  int broken = 0, intact = 0, tensile = 0, shear = 0;
};
Outcome firstStep(double eps22, double gamma12) {
  const double Y_T = 50e6, S12 = 80e6;
  StrainedLattice L = strained(30, eps22, gamma12, Y_T, S12, false);
  Simulation sim(L.world, L.params);
  sim.step();  // the bond phase reads the stress of the constructor's force evaluation
  const BondArrays& b = L.world.bonds;
  Outcome o;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.type[k] == static_cast<std::uint8_t>(BondType::Fibre)) {
      EXPECT_FALSE(b.broken[k]);
      continue;
    }
    if (!interior(L.world, b.i[k]) || !interior(L.world, b.j[k])) continue;
    if (!b.broken[k]) ++o.intact;
    else ++o.broken;
    o.tensile += b.failureMode(k) == FailureMode::Tensile;
    o.shear += b.failureMode(k) == FailureMode::Shear;
  }
  return o;
}

TEST(HashinMatrix, TransverseTensionFailsAtYT) {
  const double eps_at_YT = 50e6 / (kLambda + 2 * kMu);
  const Outcome below = firstStep(0.99 * eps_at_YT, 0), above = firstStep(1.01 * eps_at_YT, 0);
  EXPECT_EQ(below.broken, 0);
  EXPECT_GT(below.intact, 50);
  EXPECT_EQ(above.intact, 0);
  EXPECT_EQ(above.tensile, above.broken);
}

TEST(HashinMatrix, InPlaneShearFailsAtS12) {
  const double gamma_at_S12 = 80e6 / kMu;
  const Outcome below = firstStep(0, 0.99 * gamma_at_S12), above = firstStep(0, 1.01 * gamma_at_S12);
  EXPECT_EQ(below.broken, 0);
  EXPECT_EQ(above.intact, 0);
  EXPECT_EQ(above.shear, above.broken);
  EXPECT_GT(above.broken, 50);
}

}  // namespace
}  // namespace chipdem

namespace chipdem {
namespace {

TEST(HashinMatrix, BondBetweenClampedDiscsDoesNotFailOnTheirStress) {
  // A clamped disc's virial lacks the clamp's reaction (disc_stress.h): the rule ignores it.
  StrainedLattice L = strained(30, 1.5 * 50e6 / (kLambda + 2 * kMu), 0, 50e6, 80e6, true);
  Simulation sim(L.world, L.params);
  sim.step();
  for (std::size_t k = 0; k < L.world.bonds.size(); ++k) ASSERT_FALSE(L.world.bonds.broken[k]) << k;
}

}  // namespace
}  // namespace chipdem
