#include "render/beside.h"

#include <vtkImageData.h>
#include <vtkPNGReader.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render/frame_renderer.h"
#include "render/image_compose.h"
#include "render/movie_writer.h"

namespace chipdem::render {

namespace fs = std::filesystem;

namespace {
std::string num(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

bool isPng(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png";
}

std::vector<std::string> pngsIn(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && isPng(entry.path())) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

void validateBesideOptions(const BesideOptions& o) {
  if (o.source.empty())
    throw RenderInputError("--beside-scale, --beside-fps, --beside-cut-speed and --beside-first-cut-um need --beside "
                           "DIR_OR_MOVIE: a folder of PNG frames or a movie file");
  if (!(o.um_per_px > 0) || !std::isfinite(o.um_per_px))
    throw RenderInputError(o.um_per_px == 0 ? "--beside needs --beside-scale UM_PER_PX: the micrometres one pixel of "
                                              "the camera frames spans (from a scale bar or a graticule in them)"
                                            : "--beside-scale " + num(o.um_per_px) +
                                                  " is not a scale: give the micrometres per pixel of the camera "
                                                  "frames, a positive number");
  if (!(o.frame_rate_per_s >= 0) || !std::isfinite(o.frame_rate_per_s))
    throw RenderInputError("--beside-fps " + num(o.frame_rate_per_s) +
                           " is not a frame rate: give the camera's frames per second (a positive number)");
  if (!(o.cutting_speed_m_per_s >= 0) || !std::isfinite(o.cutting_speed_m_per_s))
    throw RenderInputError("--beside-cut-speed " + num(o.cutting_speed_m_per_s) +
                           " is not a speed: give the experiment's cutting speed in m/s (a positive number)");
  if (o.cutting_speed_m_per_s > 0 && o.frame_rate_per_s == 0)
    throw RenderInputError("--beside-cut-speed needs --beside-fps: the camera's frame rate turns frames into cut length");
  if (!std::isnan(o.first_cut_um) && o.frame_rate_per_s == 0)
    throw RenderInputError("--beside-first-cut-um needs --beside-fps: without a frame rate the frames are paired in order");
}

CameraFrames::CameraFrames(const std::string& source, const std::string& work_dir) {
  std::error_code ec;
  if (!fs::exists(source, ec))
    throw RenderInputError("--beside " + source + ": no such file or folder (give a folder of PNG frames or a movie)");
  if (fs::is_directory(source, ec)) {
    files_ = pngsIn(source);
    if (files_.empty())
      throw RenderInputError("--beside " + source + ": the folder holds no .png frames (give a folder of PNG frames, "
                             "read in name order, or a movie file)");
  } else {
    if (!ffmpegAvailable())
      throw RenderInputError("--beside " + source + ": decoding a movie needs the ffmpeg program on PATH (or give a "
                             "folder of PNG frames)");
    fs::create_directories(work_dir, ec);
    if (ec) throw RenderInputError("--beside: cannot create " + work_dir + " to decode the movie into: " + ec.message());
    const std::string cmd = "ffmpeg -v error -nostdin -i " + shellQuote(source) + " -vsync 0 " +
                            shellQuote((fs::path(work_dir) / "camera_%06d.png").string()) + " > /dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    files_ = pngsIn(work_dir);
    if (rc != 0 || files_.empty())
      throw RenderInputError("--beside " + source + ": ffmpeg could not decode it to frames (exit status " +
                             std::to_string(rc) + "); give a movie ffmpeg reads or a folder of PNG frames");
  }
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  for (const std::string& f : files_) {
    if (!reader->CanReadFile(f.c_str()))
      throw RenderInputError("--beside: " + f + " is not a readable PNG image (give PNG frames only)");
    reader->SetFileName(f.c_str());
    reader->UpdateInformation();
    int ext[6];
    reader->GetDataExtent(ext);
    const int w = ext[1] - ext[0] + 1, h = ext[3] - ext[2] + 1;
    if (w <= 0 || h <= 0) throw RenderInputError("--beside: " + f + " has no pixels");
    if (width_ == 0) width_ = w, height_ = h;
    else if (w != width_ || h != height_)
      throw RenderInputError("--beside: " + f + " is " + std::to_string(w) + "x" + std::to_string(h) + " but " +
                             files_.front() + " is " + std::to_string(width_) + "x" + std::to_string(height_) +
                             " (give frames of one size)");
  }
}

vtkSmartPointer<vtkImageData> CameraFrames::read(std::size_t k) const {
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(files_.at(k).c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || img->GetDimensions()[0] != width_ || img->GetDimensions()[1] != height_)
    throw RenderInputError("--beside: cannot read " + files_[k] + " (a damaged PNG?)");
  auto rgb = blankRgb(width_, height_, 0);
  blit(img, rgb, 0, 0);
  return rgb;
}

std::vector<std::size_t> matchCameraFrames(const std::vector<double>& cut_m, std::size_t count, const BesideOptions& o,
                                           double run_speed) {
  std::vector<std::size_t> match;
  if (cut_m.empty()) return match;
  if (o.frame_rate_per_s == 0) {
    if (count != cut_m.size())
      throw RenderInputError("--beside: " + std::to_string(count) + " camera frame(s) for " +
                             std::to_string(cut_m.size()) +
                             " simulated frame(s); without --beside-fps they are paired in order and the counts must "
                             "be equal: give as many camera frames, choose --frames to match, or give --beside-fps "
                             "(and --beside-cut-speed) to pair them at equal cut length");
    for (std::size_t k = 0; k < count; ++k) match.push_back(k);
    return match;
  }
  const double speed = o.cutting_speed_m_per_s > 0 ? o.cutting_speed_m_per_s : run_speed;
  if (!(speed > 0))
    throw RenderInputError("--beside-fps: the run has no cutting speed; give --beside-cut-speed M_PER_S");
  const double first_um = std::isnan(o.first_cut_um) ? cut_m.front() * 1e6 : o.first_cut_um;
  const double um_per_frame = speed * 1e6 / o.frame_rate_per_s;
  const double last_um = first_um + um_per_frame * static_cast<double>(count - 1);
  for (double c : cut_m) {
    const double k = std::round((c * 1e6 - first_um) / um_per_frame);
    if (k < 0 || k > static_cast<double>(count - 1))
      throw RenderInputError("--beside: the simulated frames span a cut of " + num(cut_m.front() * 1e6) + " to " +
                             num(cut_m.back() * 1e6) + " um but the " + std::to_string(count) + " camera frames at " +
                             num(o.frame_rate_per_s) + " frames/s and " + num(speed) + " m/s span " + num(first_um) +
                             " to " + num(last_um) + " um (" + num(um_per_frame) +
                             " um a frame); give more camera frames, fewer --frames, or check --beside-fps, "
                             "--beside-cut-speed and --beside-first-cut-um");
    match.push_back(static_cast<std::size_t>(k));
  }
  return match;
}

vtkSmartPointer<vtkImageData> composeBeside(vtkImageData* sim, double sim_um_per_px, vtkImageData* camera,
                                            double camera_um_per_px, double bar_um, const std::string& caption) {
  int sd[3], cd[3];
  sim->GetDimensions(sd);
  camera->GetDimensions(cd);
  const int w = sd[0], h = sd[1];
  auto out = blankRgb(2 * w, h, 12);
  blit(sim, out, 0, 0);
  // The camera frame at the simulated frame's scale (bilinear), centred in its panel.
  const double f = camera_um_per_px / sim_um_per_px;  // panel pixels per camera pixel
  const int cc = camera->GetNumberOfScalarComponents();
  const auto* src = static_cast<const unsigned char*>(camera->GetScalarPointer());
  auto* dst = static_cast<unsigned char*>(out->GetScalarPointer());
  for (int y = 0; y < h; ++y) {
    const double sy = (y + 0.5 - 0.5 * h) / f + 0.5 * cd[1] - 0.5;
    if (sy < -0.5 || sy > cd[1] - 0.5) continue;
    const int y0 = std::clamp(static_cast<int>(std::floor(sy)), 0, cd[1] - 1), y1 = std::min(y0 + 1, cd[1] - 1);
    const double fy = std::clamp(sy - y0, 0.0, 1.0);
    for (int x = 0; x < w; ++x) {
      const double sx = (x + 0.5 - 0.5 * w) / f + 0.5 * cd[0] - 0.5;
      if (sx < -0.5 || sx > cd[0] - 0.5) continue;
      const int x0 = std::clamp(static_cast<int>(std::floor(sx)), 0, cd[0] - 1), x1 = std::min(x0 + 1, cd[0] - 1);
      const double fx = std::clamp(sx - x0, 0.0, 1.0);
      unsigned char* to = dst + (static_cast<std::size_t>(y) * static_cast<std::size_t>(2 * w) + static_cast<std::size_t>(w + x)) * 3;
      for (int c = 0; c < 3; ++c) {
        auto at = [&](int px, int py) {
          return static_cast<double>(src[(static_cast<std::size_t>(py) * static_cast<std::size_t>(cd[0]) + static_cast<std::size_t>(px)) * static_cast<std::size_t>(cc) + static_cast<std::size_t>(std::min(c, cc - 1))]);
        };
        const double v = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) + fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
        to[c] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  // The camera panel's scale bar, where and as long as the simulated panel's (same scale), and
  // its caption; both on a dark box so they read on any frame.
  const int margin = std::max(4, h / 60), font = std::max(9, h / 28), small = std::max(8, font * 4 / 5);
  const unsigned char white[3] = {255, 255, 255}, black[3] = {0, 0, 0};
  const int thick = static_cast<int>(std::max(3.0, h / 90.0));
  const int barPx = static_cast<int>(std::lround(bar_um / sim_um_per_px));
  const int bx = w + 2 * margin, by = 2 * margin;
  char bar[64];
  std::snprintf(bar, sizeof bar, " %g \xC2\xB5m ", bar_um);
  fillRect(out, bx - 2, by - 2, bx + std::max(barPx, labelWidth(bar, small)) + 2, by + thick + small + 8, black, 0.55);
  fillRect(out, bx, by, bx + barPx, by + thick, white);
  drawLabel(bar, out, bx, by + thick + 3, w - 4 * margin, small, white);
  const std::string label = " " + caption + " ";
  const int ly = h - margin - font - font / 3;
  fillRect(out, w + margin, ly - 2, w + margin + std::min(w - 2 * margin, labelWidth(label, font)), h - margin, black,
           0.55);
  drawLabel(label, out, w + margin, ly, w - 2 * margin, font, white);
  // A thin divider between the panels.
  fillRect(out, w - 1, 0, w + 1, h, white, 0.6);
  return out;
}

}  // namespace chipdem::render
