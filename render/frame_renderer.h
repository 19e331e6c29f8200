#pragma once
// Renders one frame of a run (in-memory RunStatic + FrameState, no file needed) as a side view
// of the cutting zone: particles as shaded sphere impostors (vtkPointGaussianMapper with a
// sphere-splat shader), the tool as a solid silhouette, overlays and legend.
#include <cstdint>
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

// The camera mode's camera: its frame rate and exposure (the exposure blurs each disc along its
// path from its stored velocity), and the sensor's look. Noise and vignetting are off by default
// and seeded: the same options give the same frames.
struct CameraOptions {
  double frame_rate_per_s = 100000;  // shown in the key; the exposure may not exceed 1 / frame rate
  double exposure_s = 1e-6;          // 0: a sharp frame
  double sensor_noise = 0;           // standard deviation of the noise, grey levels (0..255)
  double vignetting = 0;             // darkening in the corners, 0..1
  std::uint32_t noise_seed = 1;
  int max_subframes = 16;            // sub-frames of the exposure at most (one per 3 px of travel)
};

// Throws RenderInputError naming the option (--camera-fps, --exposure-us, --sensor-noise,
// --vignetting) and the valid range.
void validateCameraOptions(const CameraOptions& camera);

// "100 000 frames/s, exposure 1 us" (with the micro sign): the camera key's text.
std::string cameraKeyText(const CameraOptions& camera);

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
  CameraOptions camera;  // the camera mode's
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
  // The last rendered frame's window and its sub-frames of the exposure (1: sharp).
  const ViewWindow& lastView() const;
  int lastSubframes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes an image as PNG; throws std::runtime_error naming the path on failure.
void writePng(vtkImageData* image, const std::string& path);
// "frame_000042.png"
std::string frameFileName(int frame_index);

}  // namespace chipdem::render
