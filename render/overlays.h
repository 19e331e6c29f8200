#pragma once
// Frame overlays: simulated time (us) and cut length, current F_c and F_t (N/mm), a scale bar
// in um, the colour mode's name and its key: a colour bar with its title above it for
// quantitative modes, colour swatches for discrete ones (material), the camera's frame rate and
// exposure for the camera mode.
#include <memory>
#include <optional>
#include <string>

#include "engine/io/run_reader.h"
#include "render/color_modes.h"
#include "render/view_framing.h"

class vtkRenderer;

namespace chipdem::render {

// Scale bar length: 1, 2 or 5 x 10^k um, close to `fraction` of the window width.
double niceScaleBarLength_um(double window_width_um, double fraction = 0.18);

// A text's box in display pixels (origin bottom-left).
struct TextBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The largest font size <= `font_px` (at least 6) at which `text` is at most `max_width_px` wide.
int fittedFontSize(const std::string& text, int font_px, int max_width_px);
// Where the colour bar's title lies in a w x h frame: right-aligned above the bar, its font
// shrunk until it fits within the frame.
TextBox legendTitleBox(const std::string& title, int width_px, int height_px);

class Overlays {
 public:
  explicit Overlays(vtkRenderer* renderer);
  ~Overlays();
  void update(const io::FrameState& frame, const ViewWindow& view, int width_px, int height_px,
              const ColorMode& mode, const ColorResult& colors, const std::string& camera_key = "");

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chipdem::render
