#include "render/camera_look.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "render/frame_geometry.h"

namespace chipdem::render {

namespace {

bool intactAt(const io::BondTable& bonds, std::size_t k, double time_s) {
  const double tb = bonds.broken_time_s[k];
  return std::isnan(tb) || tb > time_s;
}

// A poly data with float points, an "rgb" scalar array and empty cells, reused frame to frame.
struct Builder {
  vtkSmartPointer<vtkPolyData> pd;
  vtkPoints* points = nullptr;
  vtkUnsignedCharArray* rgb = nullptr;
  vtkSmartPointer<vtkCellArray> cells = vtkSmartPointer<vtkCellArray>::New();

  explicit Builder(vtkSmartPointer<vtkPolyData>& target) {
    if (!target) target = vtkSmartPointer<vtkPolyData>::New();
    pd = target;
    if (!pd->GetPoints()) {
      auto p = vtkSmartPointer<vtkPoints>::New();
      p->SetDataTypeToFloat();
      pd->SetPoints(p);
    }
    points = pd->GetPoints();
    points->SetNumberOfPoints(0);
    rgb = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetArray(kColorArrayName));
    if (!rgb) {
      auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
      c->SetName(kColorArrayName);
      c->SetNumberOfComponents(3);
      pd->GetPointData()->SetScalars(c);
      rgb = c;
    }
    rgb->SetNumberOfTuples(0);
  }
  vtkIdType add(double x, double y, double z, const Rgb8& c) {
    const vtkIdType id = points->InsertNextPoint(x, y, z);
    const unsigned char v[3] = {c.r, c.g, c.b};
    rgb->InsertNextTypedTuple(v);
    return id;
  }
  void polys() {
    pd->SetPolys(cells);
    points->Modified();
    rgb->Modified();
    pd->Modified();
  }
};

Rgb8 scaled(const Rgb8& c, double f) {
  auto s = [f](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * f), 0L, 255L)); };
  return {s(c.r), s(c.g), s(c.b)};
}

}  // namespace

BondNetwork buildBondNetwork(const io::BondTable& bonds, std::size_t particles) {
  BondNetwork net;
  net.bonds = &bonds;
  // Each disc's bonded neighbours, ascending: (neighbour, bond index).
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> adj(particles);
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const std::int32_t i = bonds.i[k], j = bonds.j[k];
    if (i < 0 || j < 0 || i == j || static_cast<std::size_t>(i) >= particles ||
        static_cast<std::size_t>(j) >= particles)
      continue;
    adj[static_cast<std::size_t>(i)].push_back({j, static_cast<std::int32_t>(k)});
    adj[static_cast<std::size_t>(j)].push_back({i, static_cast<std::int32_t>(k)});
    if (bonds.type[k] == static_cast<std::uint8_t>(io::BondType::kFibre))
      net.fibre_bonds.push_back(static_cast<std::int32_t>(k));
  }
  for (auto& a : adj) std::sort(a.begin(), a.end());
  auto bondBetween = [&](std::int32_t b, std::int32_t c) -> std::int32_t {
    const auto& list = adj[static_cast<std::size_t>(b)];
    const auto it = std::lower_bound(list.begin(), list.end(), std::pair<std::int32_t, std::int32_t>{c, -1});
    return it != list.end() && it->first == c ? it->second : -1;
  };
  for (std::size_t a = 0; a < particles; ++a) {
    const auto& list = adj[a];
    for (std::size_t p = 0; p < list.size(); ++p) {
      if (list[p].first <= static_cast<std::int32_t>(a)) continue;
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        if (list[q].first == list[p].first) continue;
        const std::int32_t bc = bondBetween(list[p].first, list[q].first);
        if (bc < 0) continue;
        net.triangle_discs.push_back({static_cast<std::int32_t>(a), list[p].first, list[q].first});
        net.triangle_bonds.push_back({list[p].second, list[q].second, bc});
      }
    }
  }
  return net;
}

void buildCameraGeometry(const io::RunStatic& run, const io::FrameState& frame, const BondNetwork& net,
                         const std::vector<Rgb8>& disc_rgb, const std::vector<Rgb8>& continuum_rgb,
                         double shift_s, const ViewBox& view, CameraGeometry& out) {
  const std::size_t n = run.particleCount();
  const double t = frame.time_s;
  std::vector<float> x(n), y(n);
  std::vector<std::uint8_t> seen(n, 0);
  const bool moving = shift_s != 0 && frame.velocity_m_per_s.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    double px = frame.position_m[i][0], py = frame.position_m[i][1];
    if (moving) {
      px += frame.velocity_m_per_s[i][0] * shift_s;
      py += frame.velocity_m_per_s[i][1] * shift_s;
    }
    x[i] = static_cast<float>(px * kMetresToRenderUnits);
    y[i] = static_cast<float>(py * kMetresToRenderUnits);
    seen[i] = std::isfinite(x[i]) && std::isfinite(y[i]) && view.contains(x[i], y[i]);
  }
  const io::BondTable* bonds = net.bonds;

  // The matrix: intact triangles with a corner in view, one point per corner (flat per disc).
  {
    Builder b(out.continuum);
    b.cells->Reset();
    std::vector<vtkIdType> id(n, -1);
    for (std::size_t k = 0; k < net.triangle_discs.size(); ++k) {
      const auto& d = net.triangle_discs[k];
      const auto u = static_cast<std::size_t>(d[0]), v = static_cast<std::size_t>(d[1]),
                 w = static_cast<std::size_t>(d[2]);
      if (!(seen[u] || seen[v] || seen[w])) continue;
      const auto& e = net.triangle_bonds[k];
      if (!intactAt(*bonds, static_cast<std::size_t>(e[0]), t) || !intactAt(*bonds, static_cast<std::size_t>(e[1]), t) ||
          !intactAt(*bonds, static_cast<std::size_t>(e[2]), t))
        continue;
      vtkIdType tri[3];
      for (int c = 0; c < 3; ++c) {
        const auto q = static_cast<std::size_t>(d[static_cast<std::size_t>(c)]);
        if (id[q] < 0) id[q] = b.add(x[q], y[q], 0.0, continuum_rgb[q]);
        tri[c] = id[q];
      }
      b.cells->InsertNextCell(3, tri);
    }
    b.polys();
  }

  // The fibres: a ribbon along every intact fibre bond in view.
  {
    Builder b(out.strands);
    b.cells->Reset();
    for (std::int32_t kk : net.fibre_bonds) {
      const auto k = static_cast<std::size_t>(kk);
      const auto i = static_cast<std::size_t>(bonds->i[k]), j = static_cast<std::size_t>(bonds->j[k]);
      if (!(seen[i] || seen[j]) || !intactAt(*bonds, k, t)) continue;
      const double dx = x[j] - x[i], dy = y[j] - y[i], len = std::hypot(dx, dy);
      if (!(len > 0)) continue;
      const double hw = kStrandHalfWidth * 0.5 * (run.radius_m[i] + run.radius_m[j]) * kMetresToRenderUnits;
      const double nx = -dy / len * hw, ny = dx / len * hw;
      const vtkIdType quad[4] = {b.add(x[i] + nx, y[i] + ny, 0.5, disc_rgb[i]),
                                 b.add(x[i] - nx, y[i] - ny, 0.5, disc_rgb[i]),
                                 b.add(x[j] - nx, y[j] - ny, 0.5, disc_rgb[j]),
                                 b.add(x[j] + nx, y[j] + ny, 0.5, disc_rgb[j])};
      b.cells->InsertNextCell(4, quad);
    }
    b.polys();
  }

  // Round joins of the strands: the fibre discs in view, at the ribbon's width.
  {
    Builder b(out.nodes);
    auto* radius = vtkFloatArray::SafeDownCast(out.nodes->GetPointData()->GetArray(kRadiusArrayName));
    if (!radius) {
      auto r = vtkSmartPointer<vtkFloatArray>::New();
      r->SetName(kRadiusArrayName);
      out.nodes->GetPointData()->AddArray(r);
      radius = r;
    }
    radius->SetNumberOfTuples(0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!seen[i] || run.kind[i] != static_cast<std::uint8_t>(io::ParticleKind::kFibre)) continue;
      b.add(x[i], y[i], 0.6, disc_rgb[i]);
      radius->InsertNextValue(static_cast<float>(kStrandHalfWidth * run.radius_m[i] * kMetresToRenderUnits));
    }
    radius->Modified();
    b.points->Modified();
    b.rgb->Modified();
    out.nodes->Modified();
  }
}

LitTool litToolGeometry(const std::vector<io::Vec2d>& outline_m, const io::Vec2d& pos, double z_um, double band_um) {
  LitTool tool;
  std::size_t k = outline_m.size();
  if (k > 1 && outline_m.front() == outline_m.back()) --k;
  std::vector<std::array<double, 2>> p(k);
  double cx = 0, cy = 0;
  for (std::size_t i = 0; i < k; ++i) {
    p[i] = {(outline_m[i][0] + pos[0]) * kMetresToRenderUnits, (outline_m[i][1] + pos[1]) * kMetresToRenderUnits};
    cx += p[i][0] / static_cast<double>(k), cy += p[i][1] / static_cast<double>(k);
  }
  double extent = 1e-9;
  for (const auto& q : p) extent = std::max(extent, std::hypot(q[0] - cx, q[1] - cy));
  // Light from the upper left (as the sphere shading of the discs), carbide a neutral grey.
  const double lx = -0.6, ly = 0.8;
  const Rgb8 carbide{150, 152, 156};
  // Body: a fan from the centroid (the outline is star-shaped about it: a convex wedge grown by
  // the edge radius), brighter towards the light.
  {
    Builder b(tool.body);
    b.cells->Reset();
    const vtkIdType centre = b.add(cx, cy, z_um, scaled(carbide, 0.78));
    std::vector<vtkIdType> ring(k);
    for (std::size_t i = 0; i < k; ++i) {
      const double along = ((p[i][0] - cx) * lx + (p[i][1] - cy) * ly) / extent;
      ring[i] = b.add(p[i][0], p[i][1], z_um, scaled(carbide, 0.78 + 0.22 * along));
    }
    for (std::size_t i = 0; i < k; ++i) {
      const vtkIdType tri[3] = {centre, ring[i], ring[(i + 1) % k]};
      b.cells->InsertNextCell(3, tri);
    }
    b.polys();
  }
  // Faces: a band inside each edge of the outline (counter-clockwise: outward normal (dy, -dx)),
  // lit by its normal: the rake face and the edge catch the light, the flank stays darker.
  {
    Builder b(tool.faces);
    b.cells->Reset();
    for (std::size_t i = 0; i < k; ++i) {
      const auto& a = p[i];
      const auto& c = p[(i + 1) % k];
      const double dx = c[0] - a[0], dy = c[1] - a[1], len = std::hypot(dx, dy);
      if (!(len > 0)) continue;
      const double nx = dy / len, ny = -dx / len;
      const double lit = std::max(0.0, nx * lx + ny * ly);
      const Rgb8 col = scaled({255, 255, 255}, 0.45 + 0.5 * lit);
      const double ix = -nx * band_um, iy = -ny * band_um;
      const vtkIdType quad[4] = {b.add(a[0], a[1], z_um + 0.1, col), b.add(c[0], c[1], z_um + 0.1, col),
                                 b.add(c[0] + ix, c[1] + iy, z_um + 0.1, col),
                                 b.add(a[0] + ix, a[1] + iy, z_um + 0.1, col)};
      b.cells->InsertNextCell(4, quad);
    }
    b.polys();
  }
  return tool;
}

}  // namespace chipdem::render
