#include "render/view_framing.h"

#include <algorithm>

namespace chipdem::render {

ViewWindow frameCuttingZone(const io::RunGeometry& geo, const io::Vec2d& tool_position_m,
                            double aspect, const FramingOptions& opt) {
  // The depth of cut sets the scale; fall back on disc sizes when a file lacks it.
  double doc_um = geo.depth_of_cut_m * 1e6;
  if (!(doc_um > 0)) doc_um = geo.disc_diameter_m > 0 ? 15 * geo.disc_diameter_m * 1e6 : 100;
  if (!(aspect > 0)) aspect = 16.0 / 9.0;
  ViewWindow w;
  w.width_um = opt.width_depths_of_cut * doc_um;
  w.height_um = w.width_um / aspect;
  const double min_h = opt.min_height_depths_of_cut * doc_um;
  if (w.height_um < min_h) {
    w.height_um = min_h;
    w.width_um = min_h * aspect;
  }
  // The tool's edge runs along the machined surface; its x is the reference point's.
  const double surface_y_um = geo.machined_surface_y_m > 0 || geo.workpiece_height_m > 0
                                  ? geo.machined_surface_y_m * 1e6
                                  : tool_position_m[1] * 1e6;
  w.centre_x_um = tool_position_m[0] * 1e6 + opt.centre_ahead_depths_of_cut * doc_um;
  w.centre_y_um = surface_y_um + opt.centre_above_surface_depths_of_cut * doc_um;
  return w;
}

}  // namespace chipdem::render
