#pragma once
// Geometry of the `camera` colour mode: the look of a high-speed-camera image of the polished
// side face of the workpiece. The bonded network is drawn as a continuum: every triangle of three
// mutually bonded discs whose three bonds are intact at the frame's time is filled (the matrix),
// every intact fibre bond is a bright ribbon between its discs (the fibre strands; a broken fibre
// bond is a break in the strand), and the discs themselves are drawn smaller, behind, so where
// bonds broke the dark background shows through (cracks). The tool is a lit carbide insert: a
// shaded body with its faces lit from the upper left. Nothing here draws; it builds VTK data.
#include <array>
#include <cstdint>
#include <vector>

#include <vtkSmartPointer.h>

#include "engine/io/run_reader.h"
#include "render/color_modes.h"

class vtkPolyData;

namespace chipdem::render {

// The triangles and fibre bonds of a run's bond table; built once per run (topology does not
// change, only which bonds are intact).
struct BondNetwork {
  std::vector<std::array<std::int32_t, 3>> triangle_discs;
  std::vector<std::array<std::int32_t, 3>> triangle_bonds;  // indices into the bond table
  std::vector<std::int32_t> fibre_bonds;                    // indices of the fibre bonds
  const io::BondTable* bonds = nullptr;
};
BondNetwork buildBondNetwork(const io::BondTable& bonds, std::size_t particles);

struct CameraGeometry {
  vtkSmartPointer<vtkPolyData> continuum;  // filled triangles, per-point "rgb"
  vtkSmartPointer<vtkPolyData> strands;    // fibre ribbons, per-point "rgb"
  vtkSmartPointer<vtkPolyData> nodes;      // fibre disc centres (splats at the ribbon's width)
};

// Ribbon half-width and node radius relative to the disc radius.
inline constexpr double kStrandHalfWidth = 0.5;

// Builds (or refills) the camera geometry for `frame`, every disc moved by its velocity times
// `time_shift_s` (a sub-frame of the exposure). `disc_rgb` gives the strands' colours, `continuum_rgb`
// the matrix's (one per disc each). Discs with a non-finite position are left out.
void buildCameraGeometry(const io::RunStatic& run, const io::FrameState& frame, const BondNetwork& network,
                         const std::vector<Rgb8>& disc_rgb, const std::vector<Rgb8>& continuum_rgb,
                         double time_shift_s, const ViewBox& view, CameraGeometry& out);

// The tool as a lit insert: the body shaded by a gradient towards the light, its faces outlined
// by a thin band whose brightness follows the face's normal. `band_um` is the band's width.
struct LitTool {
  vtkSmartPointer<vtkPolyData> body;  // triangles, per-point "rgb"
  vtkSmartPointer<vtkPolyData> faces; // the outline band, per-point "rgb"
};
LitTool litToolGeometry(const std::vector<io::Vec2d>& outline_m, const io::Vec2d& tool_position_m, double z_um,
                        double band_um);

}  // namespace chipdem::render
