#pragma once
// Frame state -> VTK data. The render scene is built in micrometres (z = 0 for particles) so
// that VTK's float points and tolerances work at the scale of 7 um discs.
#include <vector>

#include <vtkSmartPointer.h>

#include "engine/io/run_reader.h"
#include "render/color_modes.h"

class vtkPolyData;

namespace chipdem::render {

inline constexpr double kMetresToRenderUnits = 1e6;  // render units are um
inline constexpr const char* kRadiusArrayName = "radius_um";
inline constexpr const char* kColorArrayName = "rgb";

// Points at disc centres with a "radius_um" float array (splat scale) and an "rgb" uchar[3]
// array set as the point scalars. Reuses `out` (allocated when null) so a renderer can update
// its data in place from frame to frame.
vtkSmartPointer<vtkPolyData> particlesToPolyData(const io::RunStatic& run,
                                                 const io::FrameState& frame,
                                                 const std::vector<Rgb8>& colors,
                                                 vtkSmartPointer<vtkPolyData> out = nullptr);

// Tool silhouette: /tool/outline_m translated by the frame's tool position, triangulated into a
// filled polygon at z = z_um (in front of the particles).
vtkSmartPointer<vtkPolyData> toolSilhouette(const std::vector<io::Vec2d>& outline_m,
                                            const io::Vec2d& tool_position_m, double z_um);

}  // namespace chipdem::render
