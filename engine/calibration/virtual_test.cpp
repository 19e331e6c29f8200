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
  // Gauge: between the centres of the innermost grip discs; section: the extent of the disc
  // centres across the load plus one layer spacing (the material each layer stands for).
  auto along = [&](std::int32_t i) { return shear ? w.particles.y[i] : w.particles.x[i]; };
  auto across = [&](std::size_t i) { return shear ? w.particles.x[i] : w.particles.y[i]; };
  double fixed_max = -1e300, moving_min = 1e300;
  for (auto i : s.fixed_grip) fixed_max = std::max(fixed_max, along(i));
  for (auto i : s.moving_grip) moving_min = std::min(moving_min, along(i));
  s.gauge = moving_min - fixed_max;
  std::vector<double> layers;
  for (std::size_t i = 0; i < w.particles.size(); ++i) layers.push_back(across(i));
  std::sort(layers.begin(), layers.end());
  layers.erase(std::unique(layers.begin(), layers.end(),
                           [&](double a, double b) { return std::abs(a - b) < 0.05 * d; }),
               layers.end());
  const double extent = layers.back() - layers.front();
  s.section = (extent + extent / std::max<std::size_t>(1, layers.size() - 1)) * d;
  return s;
}

double gripReaction(const World& w, const std::vector<std::int32_t>& grip) {
  double f = 0;
  for (auto i : grip) f += w.particles.fx[i];  // force of the specimen on the grip, along x
  return -f;                                   // the specimen pulls the grip back
}

// The test stops once this share of the bonds is broken: failure is then well under way.
constexpr double kStopBrokenShare = 0.1;

void summarise(StressStrainCurve& c) {
  const auto peak = std::max_element(c.stress_MPa.begin(), c.stress_MPa.end());
  if (peak == c.stress_MPa.end()) return;
  c.strength_MPa = *peak;
  c.strain_at_peak = c.strain[peak - c.stress_MPa.begin()];
  // Least-squares slope between 10 % and 50 % of the peak, before the peak: insensitive to
  // the constant offset of the quasi-static damping drag and to the start-up transient.
  const std::size_t last = peak - c.stress_MPa.begin();
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k <= last; ++k) {
    if (c.stress_MPa[k] < 0.1 * c.strength_MPa || c.stress_MPa[k] > 0.5 * c.strength_MPa) continue;
    n += 1;
    sx += c.strain[k];
    sy += c.stress_MPa[k];
    sxx += c.strain[k] * c.strain[k];
    sxy += c.strain[k] * c.stress_MPa[k];
  }
  if (n >= 2 && n * sxx - sx * sx > 0) c.modulus_GPa = (n * sxy - sx * sy) / (n * sxx - sx * sx) * 1e-3;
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
    long broken = 0;
    for (std::uint8_t b : w.bonds.broken) broken += b;
    c.broken_share.push_back(double(broken) / std::max<std::size_t>(1, w.bonds.size()));
    if (c.broken_share.back() > kStopBrokenShare) break;
  }
  summarise(c);
  return c;
}

}  // namespace chipdem
