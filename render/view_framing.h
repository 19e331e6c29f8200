#pragma once
// Where the side-view camera looks: an orthographic window on the cutting zone that follows
// the tool. Lengths in micrometres (the render scene is built in um, see frame_geometry.h).
#include "engine/io/run_reader.h"

namespace chipdem::render {

struct FramingOptions {
  // Width of the window in depths of cut; the height follows the image aspect, but never less
  // than min_height_depths_of_cut (then the width grows).
  double width_depths_of_cut = 8.0;
  double min_height_depths_of_cut = 4.0;
  // Window centre relative to the tool edge, in depths of cut: slightly ahead of the tool
  // (the chip forms at +x) and above the machined surface (the chip rises above the free surface).
  double centre_ahead_depths_of_cut = 1.5;
  double centre_above_surface_depths_of_cut = 1.1;
};

struct ViewWindow {
  double centre_x_um = 0, centre_y_um = 0;
  double width_um = 1, height_um = 1;
};

// Window for a frame: follows `tool_position_m` (the tool reference point = its lowest point).
ViewWindow frameCuttingZone(const io::RunGeometry& geo, const io::Vec2d& tool_position_m,
                            double aspect_w_over_h, const FramingOptions& opt = {});

}  // namespace chipdem::render
