#pragma once
// A user's own high-speed-camera frames beside the simulated ones (`chipdem render --beside`):
// the frames (a folder of PNG files in name order, or a movie the `ffmpeg` program decodes to
// PNG files), paired with the simulated frames at equal cut length, scaled to the simulated
// frame's micrometres per pixel and placed right of it, each panel with its scale bar.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkImageData;

namespace chipdem::render {

struct BesideOptions {
  std::string source;                // folder of PNG frames, or a movie file
  double um_per_px = 0;              // the camera frames' scale (required, > 0)
  // The camera's frame rate and the cutting speed of the experiment: with a frame rate, camera
  // frame k shows the cut at first_cut_um + k * speed / rate and each simulated frame is paired
  // with the camera frame nearest its cut length; without one, frames are paired in order and
  // the counts must be equal.
  double frame_rate_per_s = 0;
  double cutting_speed_m_per_s = 0;  // 0: the run's cutting speed
  double first_cut_um = NAN;         // cut length at the first camera frame; NaN: the first rendered frame's
};

// Throws RenderInputError naming the option when a value is missing or out of range.
void validateBesideOptions(const BesideOptions& options);

class CameraFrames {
 public:
  // Lists the frames and checks that every one is a readable PNG of one size. A movie is decoded
  // first into `work_dir` (created; the caller removes it). Throws RenderInputError saying what
  // to give (no such file or folder, no PNG in the folder, an unreadable frame, sizes differ,
  // ffmpeg missing or unable to decode).
  CameraFrames(const std::string& source, const std::string& work_dir);
  std::size_t size() const { return files_.size(); }
  const std::vector<std::string>& files() const { return files_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Frame k as RGB (grey and RGBA frames converted); throws RenderInputError naming the file.
  vtkSmartPointer<vtkImageData> read(std::size_t k) const;

 private:
  std::vector<std::string> files_;
  int width_ = 0, height_ = 0;
};

// The camera frame shown beside each simulated frame (cut lengths in m), by the rule of
// BesideOptions. Throws RenderInputError (mismatched counts, or a simulated cut length the
// camera frames do not reach, with the span each covers and what to change).
std::vector<std::size_t> matchCameraFrames(const std::vector<double>& cut_lengths_m, std::size_t camera_frames,
                                           const BesideOptions& options, double run_cutting_speed_m_per_s);

// The pair: `simulated` (RGB, its scale `sim_um_per_px`, its own overlays) left, `camera`
// resampled to the same scale and centred in a panel of the same size right, with a scale bar of
// `bar_um` and `caption` at its top left. Same height as `simulated`, twice its width.
vtkSmartPointer<vtkImageData> composeBeside(vtkImageData* simulated, double sim_um_per_px, vtkImageData* camera,
                                            double camera_um_per_px, double bar_um, const std::string& caption);

}  // namespace chipdem::render
