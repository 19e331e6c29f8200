#pragma once
// Renders one frame of a run (in-memory RunStatic + FrameState, no file needed) as a side view
// of the cutting zone: particles as shaded sphere impostors (vtkPointGaussianMapper with a
// sphere-splat shader), the tool as a solid silhouette, overlays and legend.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <vtkSmartPointer.h>

#include "engine/io/run_reader.h"
#include "render/color_modes.h"
#include "render/view_framing.h"

class vtkImageData;

namespace chipdem::render {

// Bad rendering input (unknown colour mode, size 0x0, frame/particle mismatch...).
class RenderInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderOptions {
  int width_px = 1280;
  int height_px = 720;
  std::string color_mode = "camera";
  bool overlays = true;
  FramingOptions framing;
  // Fixed scalar range for quantitative modes (steady colours over a movie); else automatic.
  std::optional<std::pair<double, double>> scalar_range;
  // Drawn across the top of every frame, overlays or not, when not empty (an incomplete run:
  // incompleteRunLabel in run_plots.h).
  std::string label;
};

class FrameRenderer {
 public:
  // Throws RenderInputError on an unknown colour mode (message lists the valid ones) or a bad size.
  explicit FrameRenderer(const RenderOptions& options);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  const RenderOptions& options() const;
  // Interface-bond failures for the `material` mode (the pointer must outlive the renderer).
  void setBonds(const io::BondTable* bonds);
  // RGB image, width_px x height_px.
  vtkSmartPointer<vtkImageData> render(const io::RunStatic& run, const io::FrameState& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes an image as PNG; throws std::runtime_error naming the path on failure.
void writePng(vtkImageData* image, const std::string& path);
// "frame_000042.png"
std::string frameFileName(int frame_index);

}  // namespace chipdem::render
