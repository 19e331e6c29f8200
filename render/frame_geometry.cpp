#include "render/frame_geometry.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <stdexcept>

namespace chipdem::render {

vtkSmartPointer<vtkPolyData> particlesToPolyData(const io::RunStatic& run,
                                                 const io::FrameState& frame,
                                                 const std::vector<Rgb8>& colors,
                                                 vtkSmartPointer<vtkPolyData> out) {
  const vtkIdType n = static_cast<vtkIdType>(run.particleCount());
  if (frame.position_m.size() != run.particleCount() || colors.size() != run.particleCount())
    throw std::invalid_argument("frame " + std::to_string(frame.index) + " has " +
                                std::to_string(frame.position_m.size()) + " positions for " +
                                std::to_string(run.particleCount()) + " particles");
  if (!out) out = vtkSmartPointer<vtkPolyData>::New();
  vtkPoints* pts = out->GetPoints();
  if (!pts) {
    auto p = vtkSmartPointer<vtkPoints>::New();
    p->SetDataTypeToFloat();
    out->SetPoints(p);
    pts = p;
  }
  pts->SetNumberOfPoints(n);
  auto* xyz = static_cast<float*>(pts->GetVoidPointer(0));

  auto* radius = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray(kRadiusArrayName));
  if (!radius) {
    auto r = vtkSmartPointer<vtkFloatArray>::New();
    r->SetName(kRadiusArrayName);
    out->GetPointData()->AddArray(r);
    radius = r;
  }
  radius->SetNumberOfTuples(n);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray(kColorArrayName));
  if (!rgb) {
    auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
    c->SetName(kColorArrayName);
    c->SetNumberOfComponents(3);
    out->GetPointData()->SetScalars(c);
    rgb = c;
  }
  rgb->SetNumberOfTuples(n);
  auto* rp = radius->GetPointer(0);
  auto* cp = rgb->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& p = frame.position_m[static_cast<std::size_t>(i)];
    xyz[3 * i] = static_cast<float>(p[0] * kMetresToRenderUnits);
    xyz[3 * i + 1] = static_cast<float>(p[1] * kMetresToRenderUnits);
    xyz[3 * i + 2] = 0.f;
    rp[i] = static_cast<float>(run.radius_m[static_cast<std::size_t>(i)] * kMetresToRenderUnits);
    const Rgb8& c = colors[static_cast<std::size_t>(i)];
    cp[3 * i] = c.r;
    cp[3 * i + 1] = c.g;
    cp[3 * i + 2] = c.b;
  }
  pts->Modified();
  radius->Modified();
  rgb->Modified();
  out->Modified();
  return out;
}

vtkSmartPointer<vtkPolyData> toolSilhouette(const std::vector<io::Vec2d>& outline_m,
                                            const io::Vec2d& tool_position_m, double z_um) {
  std::size_t k = outline_m.size();
  // The outline is closed; drop a repeated last point.
  if (k > 1 && outline_m.front() == outline_m.back()) --k;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto poly = vtkSmartPointer<vtkCellArray>::New();
  poly->InsertNextCell(static_cast<vtkIdType>(k));
  for (std::size_t i = 0; i < k; ++i) {
    const double x = (outline_m[i][0] + tool_position_m[0]) * kMetresToRenderUnits;
    const double y = (outline_m[i][1] + tool_position_m[1]) * kMetresToRenderUnits;
    poly->InsertCellPoint(pts->InsertNextPoint(x, y, z_um));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(poly);
  // The silhouette may be concave (rake face, edge arc, flank): triangulate it.
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputData(pd);
  tri->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(tri->GetOutput());
  return out;
}

}  // namespace chipdem::render
