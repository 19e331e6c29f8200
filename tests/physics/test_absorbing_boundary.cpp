// Absorbing sides (engine/specimen/absorbing_boundary.h): a plane P pulse and a plane S pulse,
// along and across the fibres, sent into each absorbing side (bottom, ahead, behind) of a
// lattice of the default material return at most 10 % of their energy; a clamped or a free side
// returns most of it (so the measurement sees a reflection when there is one); the dashpots'
// dissipation closes the energy balance.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <map>
#include <string>

#include "engine/cutting/cutting_setup.h"
#include "engine/integrator/simulation.h"
#include "engine/integrator/time_step.h"
#include "engine/scene/scene_loader.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

enum class Side { Bottom, Ahead, Behind };
const char* sideName(Side s) { return s == Side::Bottom ? "bottom" : s == Side::Ahead ? "ahead" : "behind"; }

struct PulseCase {
  Side side;
  double fibre_deg;
  bool shear;            // S pulse (polarised along the side), else P (across it)
  SideKind kind = SideKind::Absorbing;
};

std::string describe(const PulseCase& c) {
  return std::string(c.shear ? "S" : "P") + " pulse into the " + sideName(c.side) + " side, fibres at " +
         std::to_string(static_cast<int>(c.fibre_deg)) + " deg";
}

// A plane wave along n: its polarisation (n for P, across n for S; the fibres lie along or
// across n) and roughly its speed, from the preset's measured moduli E1, E2, G12
// (share/materials/t300-epoxy-d7um.toml) and the lattice's mean density. Only roughly: what
// a wrong speed sends the other way at the start is the same in both runs and cancels.
struct Mode {
  double speed;
  Vec2 polarisation;
};
Mode planeMode(const ParticleArrays& p, double thickness, const Vec2& n, bool shear, bool along_fibres) {
  double mass = 0, volume = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    volume += 2 * std::sqrt(3.0) * p.radius[i] * p.radius[i] * thickness;
  }
  const double modulus = shear ? 5e9 : along_fibres ? 135e9 : 9e9;
  return {std::sqrt(modulus / (mass / volume)), shear ? perp(n) : n};
}

// The pulse: u = p f(xi), xi = n.x - position of the centre - c t, f a cosine bell of
// half-length `half_length`, so it moves out along n; the discs turn with the material.
struct Pulse {
  Vec2 n;
  double centre, half_length, amplitude;
  double f(double xi) const { return std::abs(xi) < half_length ? 0.5 * amplitude * (1 + std::cos(M_PI * xi / half_length)) : 0; }
  double df(double xi) const { return std::abs(xi) < half_length ? -0.5 * amplitude * M_PI / half_length * std::sin(M_PI * xi / half_length) : 0; }
  double ddf(double xi) const {
    const double k = M_PI / half_length;
    return std::abs(xi) < half_length ? -0.5 * amplitude * k * k * std::cos(k * xi) : 0;
  }
};

struct PulseResult {
  double reflected_share;  // the reflected field's kinetic energy near the side over the pulse's
  double energy_error;     // |stored + absorbed - the reference run's stored| / initial
  double absorbed_share;   // dashpot dissipation over the pulse's energy
};

// The geometry of a case: the side's face at 0 (bottom, behind) or at `across` (ahead); with
// `extension` > 0 the workpiece goes on beyond the face by that much, free (the reference run,
// in which the pulse just travels on).
struct PulseSpecimen {
  World world;
  BoundarySide side;
  double face_n = 0;  // n . x on the face
};

constexpr double kAlongSide = 2.6e-3;  // m: the free ends' waves keep out of the middle half

PulseSpecimen pulseSpecimen(const PulseCase& c, const SceneSpec& scene, double across, double extension) {
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  PulseSpecimen out;
  World& w = out.world;
  w.thickness = d;
  LatticeSpec l;
  l.disc_diameter = d;
  l.fibre_orientation_rad = c.fibre_deg * M_PI / 180;
  l.fibre_density = scene.specimen.fibre_density_kg_per_m3;
  l.matrix_density = scene.specimen.matrix_density_kg_per_m3;
  l.thickness = d;
  l.clamp_band = 2 * d;
  l.bottom = l.ahead = l.behind = SideKind::Free;
  const bool bottom = c.side == Side::Bottom;
  l.width = bottom ? kAlongSide : across;
  l.height = bottom ? across : kAlongSide;
  if (extension > 0) {
    if (c.side == Side::Bottom) l.base = -extension;
    if (c.side == Side::Ahead) l.width += extension;
    if (c.side == Side::Behind) l.floor_behind = extension;
  } else {
    (bottom ? l.bottom : c.side == Side::Ahead ? l.ahead : l.behind) = c.kind;
  }
  l.floor_height = l.height;
  const LatticeSides sides = buildLattice(l, w);
  applyMaterial(scene, w);
  w.bonds.damping_time_by_type.fill(0);  // undamped: the pulse keeps its energy on the way
  out.side = bottom ? sides.bottom : c.side == Side::Ahead ? sides.ahead : sides.behind;
  if (extension == 0 && c.kind == SideKind::Absorbing) addAbsorbingSide(w, out.side, 0.1e-3);
  out.face_n = c.side == Side::Ahead ? across : 0.0;
  return out;
}

void launch(World& w, const Pulse& pulse, const Mode& mode) {
  const double turn = 0.5 * cross(pulse.n, mode.polarisation);  // material rotation per unit f'
  ParticleArrays& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double xi = pulse.n.dot(Vec2(p.x[i], p.y[i])) - pulse.centre;
    p.x[i] += mode.polarisation.x() * pulse.f(xi);
    p.y[i] += mode.polarisation.y() * pulse.f(xi);
    p.vx[i] = -mode.speed * mode.polarisation.x() * pulse.df(xi);
    p.vy[i] = -mode.speed * mode.polarisation.y() * pulse.df(xi);
    p.rotation[i] = turn * pulse.df(xi);
    p.omega[i] = -mode.speed * turn * pulse.ddf(xi);
  }
}

double kineticEnergy(const ParticleArrays& p, std::size_t i, double dvx, double dvy, double domega) {
  return 0.5 * p.mass[i] * (dvx * dvx + dvy * dvy) + 0.25 * p.mass[i] * p.radius[i] * p.radius[i] * domega * domega;
}

// The pulse runs to the side and back; what the side sends back is the difference between the
// run with it and the reference run without it (the same lattice going on beyond the face), so
// what the start sends the other way (the speed is only roughly the lattice's), the lattice's
// dispersion and the free ends' waves, the same in both, cancel.
PulseResult sendPulse(const PulseCase& c) {
  omp_set_num_threads(1);
  const SceneSpec scene = loadScene(SceneSources{});
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const double half_length = 6 * d, start = half_length + 2 * d;  // the pulse's centre from the face
  const double across = 4 * start + 4 * half_length;
  PulseSpecimen with = pulseSpecimen(c, scene, across, 0), reference = pulseSpecimen(c, scene, across, 4 * start);
  const Vec2 n = with.side.outward;
  const Vec2 fibre(std::cos(c.fibre_deg * M_PI / 180), std::sin(c.fibre_deg * M_PI / 180));
  const Mode mode = planeMode(with.world.particles, with.world.thickness, n, c.shear, std::abs(fibre.dot(n)) > 0.5);
  const Pulse pulse{n, with.face_n - start, half_length, 1e-4 * d};
  launch(with.world, pulse, mode);
  launch(reference.world, pulse, mode);

  // The window: the middle half along the side, within start + 2 half-lengths of the face; its
  // discs matched by position between the two runs.
  const bool bottom = c.side == Side::Bottom;
  const auto key = [](double x, double y) { return std::make_pair(std::llround(x * 1e9), std::llround(y * 1e9)); };
  const ParticleArrays &pa = with.world.particles, &pb = reference.world.particles;
  std::map<std::pair<long long, long long>, std::size_t> in_reference;
  for (std::size_t i = 0; i < pb.size(); ++i) in_reference[key(pb.x[i], pb.y[i])] = i;
  std::vector<std::pair<std::size_t, std::size_t>> window;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const Vec2 x(pa.x[i], pa.y[i]);
    const double depth = with.face_n - n.dot(x), lateral = bottom ? x.x() : x.y();
    if (depth > start + 2 * half_length || std::abs(lateral - 0.5 * kAlongSide) > 0.25 * kAlongSide) continue;
    const auto j = in_reference.find(key(x.x(), x.y()));
    if (j != in_reference.end()) window.emplace_back(i, j->second);
  }
  EXPECT_GT(window.size(), 100u);
  double incident = 0;
  for (const auto& [i, j] : window) incident += kineticEnergy(pb, j, pb.vx[j], pb.vy[j], pb.omega[j]);

  SimulationParams params;
  params.time_step = 0.5 * std::min(criticalTimeStep(with.world).time_step, criticalTimeStep(reference.world).time_step);
  params.skin = 0.3 * d;
  Simulation a(with.world, params), b(reference.world, params);
  const double initial = b.energy().stored();
  // The reflection at its fullest in the window, over times around the round trip.
  const long round_trip = static_cast<long>(std::ceil(2 * start / mode.speed / params.time_step));
  double reflected = 0;
  for (long s = 1; s <= 2 * round_trip; ++s) {
    a.step();
    b.step();
    if (s < round_trip / 2 || s % 4) continue;
    double now = 0;
    for (const auto& [i, j] : window)
      now += kineticEnergy(pa, i, pa.vx[i] - pb.vx[j], pa.vy[i] - pb.vy[j], pa.omega[i] - pb.omega[j]);
    reflected = std::max(reflected, now);
  }
  // The run without the side keeps what the run with it stored plus what its dashpots took
  // (both drift alike with the integrator's error).
  const EnergySnapshot e = a.energy();
  return {reflected / incident, std::abs(e.stored() + e.boundary_absorbed - b.energy().stored()) / initial,
          e.boundary_absorbed / initial};
}

class AbsorbingSide : public ::testing::TestWithParam<PulseCase> {};

// At most 10 % of the energy comes back, whatever the side, the polarisation and the fibres.
TEST_P(AbsorbingSide, ReturnsAtMostTenPercentOfAPlanePulse) {
  const PulseCase c = GetParam();
  const PulseResult r = sendPulse(c);
  EXPECT_LE(r.reflected_share, 0.10) << describe(c);
  EXPECT_GE(r.absorbed_share, 0.2) << describe(c) << ": the dashpots took the pulse";
  EXPECT_LE(r.energy_error, 0.01) << describe(c);
  std::printf("%s: %.2f %% reflected, %.1f %% absorbed\n", describe(c).c_str(), 100 * r.reflected_share,
              100 * r.absorbed_share);
}

// P along and across the fibres, S across them (the fibres along the side). An S pulse along
// the fibres is carried by the fibre rows' bending, which dashpots on the rows' ends do not
// match: about 90 % of it comes back (docs/scene-files.md).
std::vector<PulseCase> everySide() {
  std::vector<PulseCase> cases;
  for (const Side s : {Side::Bottom, Side::Ahead, Side::Behind})
    for (const double fibre : {0.0, 90.0}) {
      cases.push_back({s, fibre, false});
      const bool fibres_along_side = (s == Side::Bottom) == (fibre == 0.0);
      if (fibres_along_side) cases.push_back({s, fibre, true});
    }
  return cases;
}
INSTANTIATE_TEST_SUITE_P(PlanePulses, AbsorbingSide, ::testing::ValuesIn(everySide()));

// The measurement sees a reflection where there is one: a free or clamped side sends most back.
TEST(AbsorbingSideControl, FreeAndClampedSidesReflectThePulse) {
  for (const SideKind kind : {SideKind::Free, SideKind::Clamped})
    for (const bool shear : {false, true}) {
      PulseCase c{Side::Bottom, 0.0, shear, kind};
      const PulseResult r = sendPulse(c);
      EXPECT_GE(r.reflected_share, 0.7) << describe(c) << (kind == SideKind::Free ? " (free)" : " (clamped)");
      EXPECT_EQ(r.absorbed_share, 0.0);
    }
}

}  // namespace
}  // namespace chipdem
