#include "engine/calibration/virtual_test.h"

#include <algorithm>
#include <cmath>

#include "engine/run/cutting_setup.h"
#include "engine/run/simulation.h"
#include "engine/run/time_step.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {

const char* virtualTestName(VirtualTestKind k) {
  switch (k) {
    case VirtualTestKind::LongitudinalTension: return "longitudinal-tension";
    case VirtualTestKind::TransverseTension: return "transverse-tension";
    case VirtualTestKind::InPlaneShear: return "in-plane-shear";
  }
  return "?";
}

namespace {

struct Specimen {
  World world;
  std::vector<std::int32_t> fixed_grip, moving_grip;
  double gauge = 0;    // m, between the grips along the strain measure
  double section = 0;  // m^2, carrying the grip reaction
  Vec2 grip_velocity{0, 0};
};

Specimen buildSpecimen(const SceneSpec& scene, VirtualTestKind kind, const VirtualTestOptions& o) {
  Specimen s;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const bool shear = kind == VirtualTestKind::InPlaneShear;
  const double width = o.discs_along * d, height = o.discs_across * d, grip = o.grip_discs * d;
  LatticeSpec lattice;
  lattice.disc_diameter = d;
  lattice.fibre_orientation_rad = kind == VirtualTestKind::TransverseTension ? M_PI / 2 : 0.0;
  lattice.fibre_volume_fraction = scene.specimen.fibre_volume_fraction;
  lattice.width = width;
  lattice.height = height;
  lattice.clamp_band = 0;
  lattice.fibre_density = scene.specimen.fibre_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  lattice.matrix_density = scene.specimen.matrix_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  lattice.thickness = d;
  World& w = s.world;
  w.thickness = d;
  buildLattice(lattice, w);
  applyMaterial(scene, w);
  // Grips: bands at the ends of the load path (x for tension, y for shear).
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const double coord = shear ? w.particles.y[i] : w.particles.x[i];
    const double length = shear ? height : width;
    if (coord < grip) s.fixed_grip.push_back(static_cast<std::int32_t>(i));
    if (coord > length - grip) s.moving_grip.push_back(static_cast<std::int32_t>(i));
  }
  for (auto i : s.fixed_grip) w.particles.setClamped(i, true);
  for (auto i : s.moving_grip) w.particles.setClamped(i, true);
  s.gauge = (shear ? height : width) - 2 * grip;
  s.section = (shear ? width : height) * d;
  return s;
}

double gripReaction(const World& w, const std::vector<std::int32_t>& grip) {
  double f = 0;
  for (auto i : grip) f += w.particles.fx[i];  // force of the specimen on the grip, along x
  return -f;                                   // the specimen pulls the grip back
}

void summarise(StressStrainCurve& c) {
  const auto peak = std::max_element(c.stress_MPa.begin(), c.stress_MPa.end());
  if (peak == c.stress_MPa.end()) return;
  c.strength_MPa = *peak;
  c.strain_at_peak = c.strain[peak - c.stress_MPa.begin()];
  // Secant modulus at 30 % of the peak: robust to the start-up transient.
  for (std::size_t k = 0; k < c.stress_MPa.size(); ++k)
    if (c.stress_MPa[k] >= 0.3 * c.strength_MPa && c.strain[k] > 0) {
      c.modulus_GPa = c.stress_MPa[k] / c.strain[k] * 1e-3;
      break;
    }
}

}  // namespace

StressStrainCurve runVirtualTest(const SceneSpec& scene, VirtualTestKind kind,
                                 const VirtualTestOptions& o) {
  Specimen s = buildSpecimen(scene, kind, o);
  World& w = s.world;
  const CriticalStep critical = criticalTimeStep(w);
  SimulationParams params;
  params.time_step = scene.numerics.time_step_safety_factor * critical.time_step;
  params.skin = scene.numerics.neighbour_skin_fraction * scene.specimen.disc_diameter_um * 1e-6;
  params.max_overlap_fraction = 1.0;
  // Quasi-static: load over many wave transits of the gauge, with the slowest (fibre) wave
  // speed bounded below by that of the matrix bonds.
  const BeamSection& slow = w.bonds.sections[static_cast<int>(BondType::Interface)];
  const double density = scene.specimen.matrix_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  const double wave_speed = std::sqrt(slow.youngs_modulus * slow.width / (scene.specimen.disc_diameter_um * 1e-6) / density);
  const double loading_time = o.loading_transits * s.gauge / wave_speed;
  const double speed = o.max_strain * s.gauge / loading_time;
  for (auto i : s.moving_grip) w.particles.vx[i] = speed;
  // Mass-proportional damping of the lowest modes keeps the response quasi-static.
  params.global_damping = 2.0 * M_PI / loading_time * 4;

  Simulation sim(w, params);
  StressStrainCurve c;
  c.kind = kind;
  c.particles = static_cast<long>(w.particles.size());
  const long steps = static_cast<long>(std::ceil(loading_time / params.time_step));
  const long every = std::max(1L, steps / 400);
  for (long k = 1; k <= steps; ++k) {
    sim.step();
    if (k % every != 0) continue;
    const double strain = speed * sim.time() / s.gauge;
    const double stress = gripReaction(w, s.moving_grip) / s.section * 1e-6;
    c.strain.push_back(strain);
    c.stress_MPa.push_back(stress);
    // Stop once the specimen has clearly failed: stress below a third of its peak.
    const double peak = *std::max_element(c.stress_MPa.begin(), c.stress_MPa.end());
    if (peak > 0 && stress < peak / 3 && strain > 2 * c.strain.front()) break;
  }
  summarise(c);
  return c;
}

}  // namespace chipdem
