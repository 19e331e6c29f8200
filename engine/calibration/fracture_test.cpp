#include "engine/calibration/fracture_test.h"

#include <algorithm>
#include <cmath>

#include "engine/calibration/test_specimen.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"

namespace chipdem {

const char* fractureTestName(FractureTestKind k) {
  switch (k) {
    case FractureTestKind::DoubleCantileverBeam: return "double-cantilever-beam";
    case FractureTestKind::EndNotchedFlexure: return "end-notched-flexure";
  }
  return "?";
}

namespace {

struct FractureSpecimen {
  World world;
  std::vector<std::int32_t> moving;      // clamped discs under prescribed motion (grips, load point)
  std::vector<std::int32_t> load_discs;  // whose force is the load
  double load_sign = 1;                  // the load's sense on them: P = sign * sum f_y
  double mid_plane = 0;                  // y of the crack plane, m
  double precrack_tip = 0;               // x, m
  double crack_end = 0;                  // x where the crack's run ends the test, m
  double speed = 0;                      // of the moving discs, m/s
  double displacement_factor = 1;        // displacement = factor * speed * t
  double crossings_per_length = 1;       // bonds across the mid-plane per length, 1/m
  std::vector<std::uint8_t> crosses;     // by bond: across the mid-plane at the start
};

// The y between the two rows of disc centres nearest half the height.
double midPlane(const World& w, double height) {
  double below = -1e300, above = 1e300;
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const double y = w.particles.y[i];
    if (y <= 0.5 * height) below = std::max(below, y);
    else above = std::min(above, y);
  }
  return 0.5 * (below + above);
}

bool crossesPlane(const World& w, std::size_t k, double y) {
  const ParticleArrays& p = w.particles;
  return (p.y[w.bonds.i[k]] - y) * (p.y[w.bonds.j[k]] - y) < 0;
}

double bondMidX(const World& w, std::size_t k) {
  return 0.5 * (w.particles.x[w.bonds.i[k]] + w.particles.x[w.bonds.j[k]]);
}

FractureSpecimen buildFractureSpecimen(const SceneSpec& scene, FractureTestKind kind, const FractureTestOptions& o) {
  FractureSpecimen s;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const double length = o.discs_along * d, height = 2 * o.arm_discs * d;
  World& w = s.world;
  buildTestSpecimen(scene, length, height, 0, w);
  const ParticleArrays& p = w.particles;
  s.mid_plane = midPlane(w, height);
  // ENF: the crack grows stably from 0.7 of the half-span (a / L >= 0.7).
  s.precrack_tip = kind == FractureTestKind::DoubleCantileverBeam ? o.precrack_discs * d : 0.35 * o.discs_along * d;
  // The pre-crack: the bonds across the mid-plane behind its tip are broken from the start
  // (not failures: their faces touch as crack faces).
  long crossings = 0;
  s.crosses.assign(w.bonds.size(), 0);
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    if (!crossesPlane(w, k, s.mid_plane)) continue;
    s.crosses[k] = 1;
    ++crossings;
    if (bondMidX(w, k) < s.precrack_tip) w.bonds.broken[k] = BondArrays::kBroken;
  }
  s.crossings_per_length = crossings / length;
  double y_lo = 1e300, y_hi = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) y_lo = std::min(y_lo, p.y[i]), y_hi = std::max(y_hi, p.y[i]);
  const double grip = 2 * d;
  auto add = [&](std::vector<std::int32_t>& band, std::size_t i) { band.push_back(static_cast<std::int32_t>(i)); };
  if (kind == FractureTestKind::DoubleCantileverBeam) {
    // Both arms' ends at the cracked end, pulled apart (the load: the upper grip's pull).
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.x[i] >= grip) continue;
      add(s.moving, i);
      if (p.y[i] > s.mid_plane) add(s.load_discs, i);
    }
    s.load_sign = -1;  // the specimen pulls the upper grip down
    s.displacement_factor = 2;
    s.crack_end = s.precrack_tip + o.crack_run_share * (length - s.precrack_tip);
  } else {
    // Supports under both ends (the bottom row), the load point on the top row at mid-span.
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool bottom = p.y[i] < y_lo + 0.1 * d, top = p.y[i] > y_hi - 0.1 * d;
      if (bottom && (p.x[i] < grip || p.x[i] > length - grip)) w.particles.setClamped(i, true);
      if (top && std::abs(p.x[i] - 0.5 * length) < grip) add(s.moving, i), add(s.load_discs, i);
    }
    s.load_sign = 1;  // the specimen pushes the load point up
    s.displacement_factor = 1;
    s.crack_end = 0.5 * length - grip;
  }
  for (auto i : s.moving) w.particles.setClamped(i, true);
  return s;
}

// The crack's tip: the pre-crack's advanced by the bonds across the mid-plane that failed, at
// the lattice's count of such bonds per length (a damage zone ahead of the tip with scattered
// failures counts for what it broke, not for its furthest failure). Across the plane as built:
// the arms' motion moves the bonds' ends.
double crackTip(const World& w, const FractureSpecimen& s) {
  const BondArrays& b = w.bonds;
  long failed = 0;
  for (std::size_t e = 0; e < b.failed_bond.size(); ++e) failed += s.crosses[b.failed_bond[e]];
  return s.precrack_tip + failed / s.crossings_per_length;
}

// Least-squares slope of y over x for the samples with x >= from.
double slopeFrom(const std::vector<double>& x, const std::vector<double>& y, double from) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] < from) continue;
    n += 1, sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  }
  return n >= 3 && n * sxx - sx * sx > 0 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0;
}

}  // namespace

FractureCurve runFractureTest(const SceneSpec& scene, FractureTestKind kind, const FractureTestOptions& o) {
  FractureSpecimen s = buildFractureSpecimen(scene, kind, o);
  World& w = s.world;
  ParticleArrays& p = w.particles;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const CriticalStep critical = criticalTimeStep(w);
  SimulationParams params;
  params.time_step = scene.numerics.time_step_safety_factor * critical.time_step;
  params.skin = scene.numerics.neighbour_skin_fraction * d;
  params.max_overlap_fraction = 1.0;
  // The arms bend: the speed is a share of the slowest bar wave (across the fibres).
  const BeamSection& across = w.bonds.sections[static_cast<int>(BondType::Interface)];
  const double density = scene.specimen.matrix_density_kg_per_m3 * scene.numerics.mass_scaling_factor;
  const double wave_speed = std::sqrt(across.youngs_modulus * across.width / d / density);
  s.speed = o.speed_over_wave_speed * wave_speed;
  for (auto i : s.moving) {
    const bool upper = p.y[i] > s.mid_plane;
    p.vy[i] = kind == FractureTestKind::DoubleCantileverBeam ? (upper ? s.speed : -s.speed) : -s.speed;
  }
  const double length = o.discs_along * d;
  params.global_damping = 2 * o.lowest_mode_damping_ratio * M_PI * wave_speed / length;

  Simulation sim(w, params);
  FractureCurve c;
  c.kind = kind;
  c.particles = static_cast<long>(p.size());
  const double thickness = w.thickness, per_mm = 1e-3 / thickness;
  double work = 0;
  // The grips' work: each step the force the specimen puts on the moving discs, against
  // their velocity (midpoint in time: the forces before and after the step).
  auto gripPower = [&] {
    double power = 0;
    for (auto i : s.moving) power -= p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i];
    return power;
  };
  const double dt = params.time_step;
  // Samples every 0.05 um of displacement.
  const long every = std::max(1L, static_cast<long>(0.05e-6 / (s.displacement_factor * s.speed * dt)));
  double power_before = 0, peak_displacement = 0;
  long k = 0;
  sim.advance(o.max_steps, [&] {
    ++k;
    const double power = gripPower();
    work += 0.5 * (power_before + power) * dt;
    power_before = power;
    if (k % every != 0) return true;
    double load = 0;
    for (auto i : s.load_discs) load += p.fy[i];
    load *= s.load_sign;
    const EnergySnapshot e = sim.energy();
    const double taken = work - e.stored() - e.damping_dissipated - e.friction_dissipated;
    const double tip = crackTip(w, s);
    c.displacement_um.push_back(s.displacement_factor * s.speed * sim.time() * 1e6);
    c.load_N_per_mm.push_back(load * per_mm);
    c.crack_advance_um.push_back((tip - s.precrack_tip) * 1e6);
    c.fracture_energy_J_per_m2.push_back(tip > s.precrack_tip ? taken / ((tip - s.precrack_tip) * thickness) : 0.0);
    if (c.load_N_per_mm.back() > c.peak_load_N_per_mm) {
      c.peak_load_N_per_mm = c.load_N_per_mm.back();
      peak_displacement = c.displacement_um.back();
    }
    c.steps = k;
    // Ends when the crack has run, or when, past twice the displacement of the peak load, the
    // specimen no longer carries a twentieth of it (an arm broken off at its grip).
    const bool unloaded = c.displacement_um.back() > 2 * peak_displacement &&
                          c.load_N_per_mm.back() < 0.05 * c.peak_load_N_per_mm;
    return tip < s.crack_end && !unloaded;
  });
  // G: the slope of the energy taken against the crack area over the second half of the run
  // (past the initiation, where the process zone has formed).
  std::vector<double> area, taken;
  for (std::size_t q = 0; q < c.crack_advance_um.size(); ++q) {
    area.push_back(c.crack_advance_um[q] * 1e-6 * thickness);
    taken.push_back(c.fracture_energy_J_per_m2[q] * area.back());
  }
  const double run = area.empty() ? 0 : *std::max_element(area.begin(), area.end());
  long growing = 0;  // samples of the second half at which the crack had grown since the last
  for (std::size_t q = 1; q < area.size(); ++q) growing += area[q] >= 0.5 * run && area[q] > area[q - 1];
  // A crack that jumped (too few steps of growth for a slope): the energy over the area it ran.
  c.G_J_per_m2 = growing >= 4 ? slopeFrom(area, taken, 0.5 * run)
                              : (c.fracture_energy_J_per_m2.empty() ? 0.0 : c.fracture_energy_J_per_m2.back());
  const double ligament = s.crack_end - s.precrack_tip;
  c.propagated = run / thickness >= 0.25 * ligament;
  c.bonds_broken = static_cast<long>(w.bonds.failed_bond.size());
  return c;
}

}  // namespace chipdem
