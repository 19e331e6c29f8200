#include "render/synthetic_state.h"

#include <algorithm>
#include <cmath>

namespace chipdem::render {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Deterministic jitter in [-1, 1] from two integers.
double jitter(long a, long b, unsigned salt) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 0x8DA6B343u ^
                    static_cast<std::uint32_t>(b) * 0xD8163841u ^ salt * 0xCB1AB31Fu;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return static_cast<double>(h & 0xFFFFu) / 32767.5 - 1.0;
}
}  // namespace

SyntheticCutOptions SyntheticCutOptions::forParticleCount(std::size_t n, double d) {
  SyntheticCutOptions o;
  o.disc_diameter_um = d;
  const double areaPerDisc = d * d * std::sqrt(3.0) / 2.0;
  const double area = static_cast<double>(n) * areaPerDisc;
  o.workpiece_height_um = std::sqrt(area * 0.3);
  o.workpiece_width_um = area / o.workpiece_height_um;
  o.depth_of_cut_um = 40.0 * d / 5.0;
  o.tool_x_um = std::min(0.4 * o.workpiece_width_um, 200.0 * d / 5.0 + 0.3 * o.workpiece_width_um);
  return o;
}

SyntheticRun makeSyntheticCut(const SyntheticCutOptions& o) {
  SyntheticRun s;
  io::RunStatic& run = s.run;
  io::FrameState& f = s.frame;
  const double d = o.disc_diameter_um, r = d / 2;
  const double W = o.workpiece_width_um, H = o.workpiece_height_um;
  const double doc = o.depth_of_cut_um;
  const double ySurf = H - doc;  // machined surface
  const double toolX = o.tool_x_um;
  const double theta = o.fibre_orientation_deg * kPi / 180.0;
  const double gamma = o.rake_angle_deg * kPi / 180.0;
  const double alpha = o.clearance_angle_deg * kPi / 180.0;
  const double vc = o.cutting_speed_m_per_s;
  const double rowPitch = d * std::sqrt(3.0) / 2.0;
  // Fibre stripes across the fibre direction: 3 rows fibre, 2 rows matrix (about 60 % fibre).
  const double nx = -std::sin(theta), ny = std::cos(theta);
  auto isFibre = [&](double x, double y) {
    const double c = (x * nx + y * ny) / (5 * rowPitch);
    return c - std::floor(c) < 0.6;
  };

  auto add = [&](double x, double y, bool fibre, bool clamped, double dmg, double vx, double vy,
                 double stress) {
    run.radius_m.push_back(r * 1e-6 * 0.98);
    run.kind.push_back(fibre ? 0 : 1);
    run.clamped.push_back(clamped ? 1 : 0);
    run.initial_position_m.push_back({x * 1e-6, y * 1e-6});
    f.position_m.push_back({x * 1e-6, y * 1e-6});
    f.rotation_rad.push_back(0);
    f.velocity_m_per_s.push_back({static_cast<float>(vx), static_cast<float>(vy)});
    f.damage.push_back(static_cast<float>(std::clamp(dmg, 0.0, 1.0)));
    f.stress_MPa.push_back(static_cast<float>(stress));
  };

  // Workpiece: everything below the free surface, minus what the tool has already removed
  // (x < tool, above the machined surface) and minus the tool body itself.
  const long rows = static_cast<long>(H / rowPitch);
  const long cols = static_cast<long>(W / d);
  for (long j = 0; j <= rows; ++j) {
    for (long i = 0; i <= cols; ++i) {
      double x = i * d + (j % 2 ? r : 0) + 0.04 * d * jitter(i, j, 1);
      double y = j * rowPitch + 0.04 * d * jitter(i, j, 2);
      if (x > W || y > H) continue;
      // Removed by the cut so far (x behind the tool above the machined surface) or inside the
      // tool (in front of the rake face).
      const double xFace = toolX + 5.0 - std::max(0.0, y - ySurf - 5.0) * std::tan(gamma);
      if (y > ySurf - 0.3 * r && x < std::max(toolX, xFace) + 0.6 * d) continue;
      // A crack ahead of and below the edge along the fibres (typical of 45 deg cuts).
      const double ex = x - toolX, ey = y - ySurf;
      const double along = ex * std::cos(theta) + ey * std::sin(theta);
      const double across = -ex * std::sin(theta) + ey * std::cos(theta);
      if (along < 0 && along > -1.2 * doc && std::fabs(across) < 0.45 * d) continue;
      const double dist = std::hypot(ex, ey);
      double dmg = std::exp(-dist / (0.35 * doc));
      if (along < 0 && along > -1.4 * doc && std::fabs(across) < 1.6 * d) dmg = std::max(dmg, 0.6);
      // Primary shear zone: from the edge up to the free surface at 35 deg.
      const double phi = 35.0 * kPi / 180.0;
      const double shearDist = std::fabs(-ex * std::sin(phi) + ey * std::cos(phi));
      if (ey > 0 && shearDist < 1.5 * d) dmg = std::max(dmg, 0.7 + 0.2 * jitter(i, j, 7));
      const double push = std::exp(-dist / (0.5 * doc));
      const double vx = vc * push * 0.6, vy = -vc * push * 0.2;
      // Compression ahead of the edge, tension below it.
      const double stress = -900 * std::exp(-dist / (0.3 * doc)) * (ex > 0 ? 1.0 : -0.4) +
                            40 * jitter(i, j, 3);
      const bool clamped = y < 3 * d || x > W - 3 * d;
      add(x, y, isFibre(x, y), clamped, dmg, vx, vy, clamped ? 0 : stress);
    }
  }
  const std::size_t workpieceCount = run.radius_m.size();

  // Chip: a band 1.4 doc thick along the rake face, curling back over the tool.
  const double tc = 1.4 * doc;
  const double ux = -std::sin(gamma), uy = std::cos(gamma);  // up the rake face
  const double vx0 = std::cos(gamma), vy0 = std::sin(gamma);  // away from the face
  const double chipLen = 2.4 * doc;
  const double er0 = 5.0 + 0.6 * d;  // edge radius + clearance from the face
  const long nu = static_cast<long>(chipLen / rowPitch), nv = static_cast<long>(tc / d);
  for (long a = 0; a <= nu; ++a) {
    for (long b = 0; b <= nv; ++b) {
      const double u = a * rowPitch + 0.8 * doc;
      const double v = b * d + (a % 2 ? r : 0) + 0.05 * d * jitter(a, b, 4);
      // Curl: the band bends backwards (towards -x) with growing u.
      const double curl = 0.22 * std::max(0.0, u - 1.2 * doc) / doc;
      const double cu = std::cos(curl), su = std::sin(curl);
      const double dx = ux * cu - uy * su, dy = ux * su + uy * cu;
      const double nxv = vx0 * cu - vy0 * su, nyv = vx0 * su + vy0 * cu;
      double x = toolX + er0 + (u - 0.8 * doc) * dx + 0.8 * doc * ux + v * nxv;
      double y = ySurf + er0 + (u - 0.8 * doc) * dy + 0.8 * doc * uy + v * nyv;
      // Segments: a gap every 0.9 doc along the band (sheared-off fibre blocks).
      const double seg = u / (0.9 * doc);
      if (seg - std::floor(seg) < 0.06) continue;
      const bool fibre = isFibre(u * 0.7 + 13 * d, v * 1.3);
      const double dmg = 0.25 + 0.5 * std::exp(-v / (0.3 * tc)) + 0.1 * jitter(a, b, 5);
      const double speed = vc * (0.55 + 0.1 * v / tc);
      add(x, y, fibre, false, dmg, speed * dx + vc * 0.3, speed * dy,
          250 * std::sin(u / doc * 2.5) + 30 * jitter(a, b, 6));
    }
  }

  // Broken interface bonds in the chip root and along the crack.
  for (std::size_t k = 0; k + 1 < run.radius_m.size(); ++k) {
    const bool chip = k >= workpieceCount;
    if (f.damage[k] > 0.55 && run.kind[k] != run.kind[k + 1] && !chip) {
      s.bonds.i.push_back(static_cast<std::int32_t>(k));
      s.bonds.j.push_back(static_cast<std::int32_t>(k + 1));
      s.bonds.type.push_back(2);
      s.bonds.broken_time_s.push_back(10e-6);
      s.bonds.failure_mode.push_back(1);
    }
  }

  io::RunGeometry& g = run.geometry;
  g.workpiece_width_m = W * 1e-6;
  g.workpiece_height_m = H * 1e-6;
  g.thickness_m = d * 1e-6;
  g.machined_surface_y_m = ySurf * 1e-6;
  g.depth_of_cut_m = doc * 1e-6;
  g.cut_length_m = (W - 100) * 1e-6;
  g.disc_diameter_m = d * 1e-6;
  g.fibre_orientation_deg = o.fibre_orientation_deg;
  g.rake_angle_deg = o.rake_angle_deg;
  g.clearance_angle_deg = o.clearance_angle_deg;
  g.edge_radius_m = 5e-6;
  g.cutting_speed_m_per_s = vc;
  g.time_step_s = 1e-9;
  run.path = "<synthetic>";
  run.format_version = 1;

  // Tool outline relative to its lowest point, counter-clockwise: flank, edge arc, rake face.
  const double toolH = 4 * doc, toolL = 5 * doc, er = 5.0;
  std::vector<io::Vec2d> ol;
  ol.push_back({-toolL * 1e-6, toolL * std::tan(alpha) * 1e-6});
  for (int k = 0; k <= 8; ++k) {  // edge arc from the flank direction round to the rake face
    const double a0 = -kPi / 2 - alpha, a1 = gamma;
    const double a = a0 + (a1 - a0) * k / 8.0;
    ol.push_back({er * std::cos(a) * 1e-6, (er + er * std::sin(a)) * 1e-6});
  }
  ol.push_back({(er * std::cos(gamma) - (toolH - er) * std::sin(gamma)) * 1e-6, toolH * 1e-6});
  ol.push_back({-toolL * 1e-6, toolH * 1e-6});
  run.tool_outline_m = ol;

  f.index = 7;
  f.step = 20000;
  f.time_s = 20e-6;
  f.cut_length_m = (toolX - 50) * 1e-6;
  f.F_c_N_per_mm = 38.25;
  f.F_t_N_per_mm = 12.5;
  f.tool_position_m = {toolX * 1e-6, ySurf * 1e-6};
  return s;
}

}  // namespace chipdem::render
