#pragma once
// Frame overlays: simulated time (us) and cut length, current F_c and F_t (N/mm), a scale bar
// in um, the colour mode's name and, for quantitative modes, a legend (scalar bar).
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

class Overlays {
 public:
  explicit Overlays(vtkRenderer* renderer);
  ~Overlays();
  void update(const io::FrameState& frame, const ViewWindow& view, int width_px, int height_px,
              const ColorMode& mode, const std::optional<Legend>& legend);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chipdem::render
