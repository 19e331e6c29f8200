#include "render/synthetic_state.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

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

  // Lattice rows run along the fibres (as the engine's lattice builder lays them): u along the
  // fibre, v across it; a row is fibre or matrix (3 fibre rows, 2 matrix rows: 60 % fibre).
  const double cu = std::cos(theta), su = std::sin(theta);
  auto fibreRow = [](long row) { return ((row % 5) + 5) % 5 < 3; };
  std::vector<long> rowOf;   // per disc: lattice row (within its body)
  std::vector<int> bodyOf;   // per disc: 0 workpiece, 1 chip
  auto tag = [&](long row, int body) {
    rowOf.push_back(row);
    bodyOf.push_back(body);
  };

  // Workpiece: everything below the free surface, minus what the tool has already removed
  // (x < tool, above the machined surface) and minus the tool body itself.
  double uMin = INFINITY, uMax = -INFINITY, vMin = INFINITY, vMax = -INFINITY;
  for (const auto& [cx, cy] : {std::pair{0.0, 0.0}, {W, 0.0}, {0.0, H}, {W, H}}) {
    uMin = std::min(uMin, cx * cu + cy * su), uMax = std::max(uMax, cx * cu + cy * su);
    vMin = std::min(vMin, -cx * su + cy * cu), vMax = std::max(vMax, -cx * su + cy * cu);
  }
  for (long j = static_cast<long>(std::floor(vMin / rowPitch)); j * rowPitch <= vMax; ++j) {
    for (long i = static_cast<long>(std::floor(uMin / d)) - 1; i * d <= uMax + d; ++i) {
      const double u = i * d + (j % 2 ? r : 0) + 0.04 * d * jitter(i, j, 1);
      const double v = j * rowPitch + 0.04 * d * jitter(i, j, 2);
      const double x = u * cu - v * su, y = u * su + v * cu;
      if (x < 0 || y < 0 || x > W || y > H) continue;
      // Removed by the cut so far (x behind the tool above the machined surface) or inside the
      // tool (in front of the rake face).
      const double xFace = toolX + 5.0 - std::max(0.0, y - ySurf - 5.0) * std::tan(gamma);
      if (y > ySurf - 0.3 * r && x < std::max(toolX, xFace) + 0.6 * d) continue;
      // A crack ahead of and below the edge along the fibres (typical of 45 deg cuts).
      const double ex = x - toolX, ey = y - ySurf;
      const double along = ex * cu + ey * su;
      const double across = -ex * su + ey * cu;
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
      add(x, y, fibreRow(j), clamped, dmg, vx, vy, clamped ? 0 : stress);
      tag(j, 0);
    }
  }

  // Chip: a band 1.4 doc thick along the rake face, curling back over the tool; its rows run
  // along the band.
  const double tc = 1.4 * doc;
  const double ux = -std::sin(gamma), uy = std::cos(gamma);  // up the rake face
  const double vx0 = std::cos(gamma), vy0 = std::sin(gamma);  // away from the face
  const double chipLen = 2.4 * doc;
  const double er0 = 5.0 + 0.6 * d;  // edge radius + clearance from the face
  const long nu = static_cast<long>(chipLen / d), nv = static_cast<long>(tc / rowPitch);
  for (long b = 0; b <= nv; ++b) {
    for (long a = 0; a <= nu; ++a) {
      const double u = a * d + (b % 2 ? r : 0) + 0.8 * doc;
      const double v = b * rowPitch + 0.05 * d * jitter(a, b, 4);
      // Curl: the band bends backwards (towards -x) with growing u.
      const double curl = 0.22 * std::max(0.0, u - 1.2 * doc) / doc;
      const double cc = std::cos(curl), sc = std::sin(curl);
      const double dx = ux * cc - uy * sc, dy = ux * sc + uy * cc;
      const double nxv = vx0 * cc - vy0 * sc, nyv = vx0 * sc + vy0 * cc;
      double x = toolX + er0 + (u - 0.8 * doc) * dx + 0.8 * doc * ux + v * nxv;
      double y = ySurf + er0 + (u - 0.8 * doc) * dy + 0.8 * doc * uy + v * nyv;
      // Segments: a gap every 0.9 doc along the band (sheared-off fibre blocks).
      const double seg = u / (0.9 * doc);
      if (seg - std::floor(seg) < 0.06) continue;
      const double dmg = 0.25 + 0.5 * std::exp(-v / (0.3 * tc)) + 0.1 * jitter(a, b, 5);
      const double speed = vc * (0.55 + 0.1 * v / tc);
      add(x, y, fibreRow(b), false, dmg, speed * dx + vc * 0.3, speed * dy,
          250 * std::sin(u / doc * 2.5) + 30 * jitter(a, b, 6));
      tag(b, 1);
    }
  }

  // The bond network: neighbours within 1.2 diameters in the same body. Along a fibre row
  // between fibre discs a fibre bond, between matrix discs a matrix bond, else an interface
  // bond (the engine's rule). Bonds between damaged discs are broken by the frame's time, more
  // often matrix and interface bonds than fibre bonds.
  {
    const std::size_t n = run.radius_m.size();
    const double cell = 1.2 * d;
    const long gx = static_cast<long>(W / cell) + 3, gy = static_cast<long>(2.5 * H / cell) + 3;
    auto cellOf = [&](std::size_t k) {
      const long cx = std::clamp(static_cast<long>(f.position_m[k][0] * 1e6 / cell) + 1, 0L, gx - 1);
      const long cy = std::clamp(static_cast<long>(f.position_m[k][1] * 1e6 / cell) + 1, 0L, gy - 1);
      return cy * gx + cx;
    };
    std::vector<std::size_t> start(static_cast<std::size_t>(gx * gy) + 1, 0), order(n);
    for (std::size_t k = 0; k < n; ++k) ++start[static_cast<std::size_t>(cellOf(k)) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) order[fill[static_cast<std::size_t>(cellOf(k))]++] = k;
    for (std::size_t k = 0; k < n; ++k) {
      const long c = cellOf(k), cx = c % gx, cy = c / gx;
      for (long oy = -1; oy <= 1; ++oy)
        for (long ox = -1; ox <= 1; ++ox) {
          const long nx2 = cx + ox, ny2 = cy + oy;
          if (nx2 < 0 || ny2 < 0 || nx2 >= gx || ny2 >= gy) continue;
          const auto cc = static_cast<std::size_t>(ny2 * gx + nx2);
          for (std::size_t q = start[cc]; q < start[cc + 1]; ++q) {
            const std::size_t m = order[q];
            if (m <= k || bodyOf[m] != bodyOf[k]) continue;
            const double ddx = (f.position_m[m][0] - f.position_m[k][0]) * 1e6;
            const double ddy = (f.position_m[m][1] - f.position_m[k][1]) * 1e6;
            if (ddx * ddx + ddy * ddy > cell * cell) continue;
            const bool fk = run.kind[k] == 0, fm = run.kind[m] == 0;
            const std::uint8_t type = fk && fm && rowOf[k] == rowOf[m] ? 0 : (!fk && !fm ? 1 : 2);
            const double share = type == 0 ? 0.25 : type == 1 ? 0.5 : 0.7;
            const bool broken = std::min(f.damage[k], f.damage[m]) > 0.55 &&
                                0.5 * (jitter(static_cast<long>(k), static_cast<long>(m), 9) + 1) < share;
            s.bonds.i.push_back(static_cast<std::int32_t>(k));
            s.bonds.j.push_back(static_cast<std::int32_t>(m));
            s.bonds.type.push_back(type);
            s.bonds.broken_time_s.push_back(broken ? 10e-6 : std::nan(""));
            s.bonds.failure_mode.push_back(broken ? 1 : 0);
          }
        }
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
