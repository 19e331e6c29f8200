#include "engine/calibration/virtual_test.h"

#include <algorithm>
#include <cmath>

#include "engine/calibration/test_specimen.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"

namespace chipdem {

const char* virtualTestName(VirtualTestKind k) {
  switch (k) {
    case VirtualTestKind::LongitudinalTension: return "longitudinal-tension";
    case VirtualTestKind::TransverseTension: return "transverse-tension";
    case VirtualTestKind::InPlaneShear: return "in-plane-shear";
    case VirtualTestKind::LongitudinalCompression: return "longitudinal-compression";
    case VirtualTestKind::TransverseCompression: return "transverse-compression";
  }
  return "?";
}

namespace {

struct Specimen {
  World world;
  std::vector<std::int32_t> fixed_grip, moving_grip;
  std::vector<std::int32_t> frame;  // shear: side bands moving with the affine field
  double gauge = 0;        // m, between the grips along the strain measure
  double gauge_start = 0;  // m, the fixed grip's inner edge (disc centres)
  double section = 0;  // m^2, carrying the grip reaction
  Vec2 grip_velocity{0, 0};
};

Specimen buildSpecimen(const SceneSpec& scene, VirtualTestKind kind, const VirtualTestOptions& o) {
  Specimen s;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const bool shear = kind == VirtualTestKind::InPlaneShear;
  const double width = o.discs_along * d, height = o.discs_across * d, grip = o.grip_discs * d;
  const bool across_fibres = kind == VirtualTestKind::TransverseTension || kind == VirtualTestKind::TransverseCompression;
  World& w = s.world;
  buildTestSpecimen(scene, width, height, across_fibres ? M_PI / 2 : 0.0, w);
  // Grips: bands at the ends of the load path (x for tension, y for shear).
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const double coord = shear ? w.particles.y[i] : w.particles.x[i];
    const double length = shear ? height : width;
    if (coord < grip) s.fixed_grip.push_back(static_cast<std::int32_t>(i));
    if (coord > length - grip) s.moving_grip.push_back(static_cast<std::int32_t>(i));
  }
  // In shear the side bands follow the homogeneous simple-shear field too (a picture frame):
  // with free sides the shear traction must vanish there, and the corners where a free side
  // meets a grip concentrate the stress and fail first, far below the material's strength.
  if (shear)
    for (std::size_t i = 0; i < w.particles.size(); ++i) {
      const double x = w.particles.x[i], y = w.particles.y[i];
      if (y >= grip && y <= height - grip && (x < grip || x > width - grip))
        s.frame.push_back(static_cast<std::int32_t>(i));
    }
  for (const auto* band : {&s.fixed_grip, &s.moving_grip, &s.frame})
    for (auto i : *band) w.particles.setClamped(i, true);
  // Gauge: between the centres of the innermost grip discs; section: the extent of the disc
  // centres across the load plus one layer spacing (the material each layer stands for).
  auto along = [&](std::int32_t i) { return shear ? w.particles.y[i] : w.particles.x[i]; };
  auto across = [&](std::size_t i) { return shear ? w.particles.x[i] : w.particles.y[i]; };
  double fixed_max = -1e300, moving_min = 1e300;
  for (auto i : s.fixed_grip) fixed_max = std::max(fixed_max, along(i));
  for (auto i : s.moving_grip) moving_min = std::min(moving_min, along(i));
  s.gauge = moving_min - fixed_max;
  s.gauge_start = fixed_max;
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
  return f;
}

// Least-squares slope of the curve over the standards' chord: 0.1-0.3 % strain in tension and
// compression (ASTM D3039, D6641), 0.2-0.6 % shear strain in shear (ASTM D3518), before the
// peak; a material that softens or hardens past its strength does not move it.
double initialModulus(const StressStrainCurve& c, std::size_t peak) {
  const bool shear = c.kind == VirtualTestKind::InPlaneShear;
  const double from = shear ? 2e-3 : 1e-3, to = shear ? 6e-3 : 3e-3;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k <= peak; ++k) {
    if (c.strain[k] < from || c.strain[k] > to) continue;
    n += 1;
    sx += c.strain[k];
    sy += c.stress_MPa[k];
    sxx += c.strain[k] * c.strain[k];
    sxy += c.strain[k] * c.stress_MPa[k];
  }
  return n >= 2 && n * sxx - sx * sx > 0 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) * 1e-3 : 0;
}

}  // namespace

StressStrainCurve runVirtualTest(const SceneSpec& scene, VirtualTestKind kind,
                                 const VirtualTestOptions& o) {
  Specimen s = buildSpecimen(scene, kind, o);
  World& w = s.world;
  const bool shear = kind == VirtualTestKind::InPlaneShear;
  const CriticalStep critical = criticalTimeStep(w);
  SimulationParams params;
  params.time_step = scene.numerics.time_step_safety_factor * critical.time_step;
  params.skin = scene.numerics.neighbour_skin_fraction * scene.specimen.disc_diameter_um * 1e-6;
  params.max_overlap_fraction = 1.0;
  // The wave that carries the load: along the fibre bonds in longitudinal tension, across the
  // interface bonds otherwise (bar wave speed of the bond, E b / d over the density).
  const bool along_fibres =
      kind == VirtualTestKind::LongitudinalTension || kind == VirtualTestKind::LongitudinalCompression;
  const double sense = isCompression(kind) ? -1.0 : 1.0;
  const BeamSection& carrier = w.bonds.sections[static_cast<int>(along_fibres ? BondType::Fibre : BondType::Interface)];
  const double density = (along_fibres ? scene.specimen.fibre_density_kg_per_m3 : scene.specimen.matrix_density_kg_per_m3) *
                         scene.numerics.mass_scaling_factor;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const double wave_speed = std::sqrt(carrier.youngs_modulus * carrier.width / d / density);
  const double transit = s.gauge / wave_speed;
  const double strain_rate = o.strain_per_transit / transit;
  const double speed = sense * strain_rate * s.gauge;
  // Affine start: every disc moves as the homogeneous strain field of the grips prescribes.
  const double origin = s.gauge_start;
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const double along = shear ? w.particles.y[i] : w.particles.x[i];
    w.particles.vx[i] = speed * std::clamp((along - origin) / s.gauge, 0.0, 1.0);
  }
  for (auto i : s.fixed_grip) w.particles.vx[i] = 0;
  for (auto i : s.moving_grip) w.particles.vx[i] = speed;
  // Mass-proportional damping, as a ratio of critical for the lowest mode (pi c / gauge): it
  // damps the waves of each bond failure; its drag (first order) cancels in the mean of the
  // two grips, and what is left raises one grip's side above the mean, so it is kept light.
  params.global_damping = 2 * o.lowest_mode_damping_ratio * M_PI / transit;

  Simulation sim(w, params);
  StressStrainCurve c;
  c.kind = kind;
  c.particles = static_cast<long>(w.particles.size());
  const long steps = static_cast<long>(std::ceil(o.max_strain / strain_rate / params.time_step));
  // Samples every 2e-5 of strain (at most): fine enough to place the peak.
  const long every = std::max(1L, static_cast<long>(2e-5 / strain_rate / params.time_step));
  long broken = 0;
  double peak = -1e300;
  std::size_t peak_index = 0;
  long k = 0;
  // In shear the moving grip is free across the specimen (no normal stress, as in a shear test
  // whose specimen may thicken): it moves as a rigid body under the specimen's normal force on
  // it, lightly damped, and the frame follows it in proportion. Held, it kept the disc rows
  // from riding over one another once they slid, and the shear load climbed without end.
  double grip_mass = 0, grip_vy = 0;
  for (auto i : s.moving_grip) grip_mass += w.particles.mass[i];
  const double dt = params.time_step;
  const auto letGripDilate = [&] {
    double normal = 0;
    for (auto i : s.moving_grip) normal += w.particles.fy[i];
    grip_vy = (grip_vy + normal / grip_mass * dt) * (1 - params.global_damping * dt);
    for (auto i : s.moving_grip) w.particles.vy[i] = grip_vy;
    for (auto i : s.frame) w.particles.vy[i] = grip_vy * std::clamp((w.particles.y[i] - origin) / s.gauge, 0.0, 1.0);
  };
  // After each step (on one thread of the team): false stops the test.
  sim.advance(steps, [&] {
    ++k;
    if (shear && o.shear_grip_free_across) letGripDilate();
    for (const auto& event : sim.lastBroken()) ++c.broken_by_type[w.bonds.type[event.bond]];
    broken += static_cast<long>(sim.lastBroken().size());
    if (k % every != 0 && k != steps) return true;
    const double reaction = 0.5 * (gripReaction(w, s.fixed_grip) - gripReaction(w, s.moving_grip));
    c.strain.push_back(sense * speed * sim.time() / s.gauge);
    c.stress_MPa.push_back(sense * reaction / s.section * 1e-6);
    c.broken_share.push_back(double(broken) / std::max<std::size_t>(1, w.bonds.size()));
    c.steps = k;
    if (c.stress_MPa.back() > peak) {
      peak = c.stress_MPa.back();
      peak_index = c.stress_MPa.size() - 1;
    } else if (c.stress_MPa.back() < (1 - o.drop_fraction) * peak) {
      c.failed = true;
      return false;
    }
    return true;
  });
  if (c.stress_MPa.empty()) return c;
  c.strength_MPa = c.stress_MPa[peak_index];
  c.strain_at_peak = c.strain[peak_index];
  c.modulus_GPa = initialModulus(c, peak_index);
  return c;
}

}  // namespace chipdem
