#include "render/render_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <regex>
#include <sstream>
#include <thread>

#include "engine/io/run_reader.h"
#include "render/background_png_writer.h"
#include "render/movie_writer.h"
#include "render/overlays.h"

#include <vtkImageData.h>

#include <cmath>
#include <optional>
#include "render/run_plots.h"

namespace chipdem::render {

namespace fs = std::filesystem;

FrameRange FrameRange::parse(const std::string& text) {
  FrameRange r;
  if (text.empty() || text == "all") return r;
  static const std::regex single(R"(\s*(\d+)\s*)");
  static const std::regex range(R"(\s*(\d*)\s*:\s*(\d*)\s*(?::\s*(\d+)\s*)?)");
  std::smatch m;
  try {
    if (std::regex_match(text, m, single)) {
      r.first = r.last = std::stoi(m[1]);
      return r;
    }
    if (std::regex_match(text, m, range)) {
      r.first = m[1].length() ? std::stoi(m[1]) : 0;
      r.last = m[2].length() ? std::stoi(m[2]) : -1;
      r.step = m[3].length() ? std::stoi(m[3]) : 1;
      if (r.step <= 0) throw RenderInputError("bad --frames \"" + text + "\": step must be >= 1");
      if (r.last >= 0 && r.last < r.first)
        throw RenderInputError("bad --frames \"" + text + "\": last is before first");
      return r;
    }
  } catch (const std::out_of_range&) {
    throw RenderInputError("bad --frames \"" + text + "\": number too large");
  }
  throw RenderInputError("bad --frames \"" + text + "\" (expected all, K or first:last[:step])");
}

std::vector<int> FrameRange::resolve(int count) const {
  if (count <= 0) throw RenderInputError("the run has no frames to render");
  const int lastIdx = last < 0 ? count - 1 : last;
  if (first >= count)
    throw RenderInputError("--frames starts at " + std::to_string(first) + " but the run has " +
                           std::to_string(count) + " frames (0.." + std::to_string(count - 1) + ")");
  std::vector<int> out;
  for (int k = first; k <= std::min(lastIdx, count - 1); k += step) out.push_back(k);
  return out;
}

std::pair<double, double> parseScalarRange(const std::string& text) {
  static const std::regex re(R"(\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*)");
  std::smatch m;
  const std::string expected = " (expected MIN:MAX with MIN < MAX, e.g. 0:5 or -500:500)";
  if (!std::regex_match(text, m, re)) throw RenderInputError("bad --range \"" + text + "\"" + expected);
  double lo = 0, hi = 0;
  try {
    std::size_t a = 0, b = 0;
    lo = std::stod(m[1], &a);
    hi = std::stod(m[2], &b);
    if (a != m[1].str().size() || b != m[2].str().size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw RenderInputError("bad --range \"" + text + "\": not two numbers" + expected);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw RenderInputError("bad --range \"" + text + "\": MIN must be below MAX" + expected);
  return {lo, hi};
}

void parseImageSize(const std::string& text, int& w, int& h) {
  static const std::regex re(R"(\s*(\d+)\s*[xX]\s*(\d+)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, re))
    throw RenderInputError("bad --size \"" + text + "\" (expected WxH, e.g. 1280x720)");
  try {
    w = std::stoi(m[1]);
    h = std::stoi(m[2]);
  } catch (const std::out_of_range&) {
    throw RenderInputError("bad --size \"" + text + "\": number too large");
  }
  if (w <= 0 || h <= 0)
    throw RenderInputError("bad --size \"" + text + "\": width and height must be at least 1");
  if (w > 16384 || h > 16384)
    throw RenderInputError("bad --size \"" + text + "\": at most 16384x16384");
}

static void prepareOutputFolder(const std::string& dir) {
  if (dir.empty()) throw RenderInputError("no output folder given (--out DIR)");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputFolderError("cannot create output folder " + dir + ": it exists and is not a folder");
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw OutputFolderError("cannot create output folder " + dir + ": " + ec.message());
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputFolderError("output folder " + dir + " is not writable");
}

// What a render of this size holds at once: the frame being drawn and those waiting for their
// PNG encoder (RGBA each, twice: the GL buffer and its copy), and the discs' geometry.
static double renderMemoryBytes(const RenderRunOptions& opt, long discs) {
  const double image = 4.0 * opt.render.width_px * opt.render.height_px;
  const int in_flight = 2 + std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  return 2 * image * in_flight + 512.0 * static_cast<double>(discs);
}

static std::string notEnoughMemory(const std::string& path, const RenderRunOptions& opt) {
  long discs = 0;
  try {
    discs = static_cast<long>(io::RunReader(path).staticData().particleCount());
  } catch (const std::exception&) {  // only for the message
  }
  std::ostringstream s;
  s.precision(3);
  s << "not enough memory to render " << opt.render.width_px << "x" << opt.render.height_px << " frames of "
    << discs << " discs: it needs about " << renderMemoryBytes(opt, discs) / 1e9
    << " GB; choose a smaller --size or free memory";
  return s.str();
}

RenderRunResult renderRunFrames(const std::string& path, const RenderRunOptions& opt) {
  // Cheap checks first, so that bad options fail before the file is even read.
  if (!findColorMode(opt.render.color_mode))
    throw RenderInputError("unknown colour mode \"" + opt.render.color_mode +
                           "\"; valid modes: " + colorModeNames());
  if (opt.render.width_px <= 0 || opt.render.height_px <= 0)
    throw RenderInputError("image size must be at least 1x1, got " +
                           std::to_string(opt.render.width_px) + "x" +
                           std::to_string(opt.render.height_px));
  const ColorMode* mode = findColorMode(opt.render.color_mode);
  if (opt.render.scalar_range && !mode->has_legend)
    throw RenderInputError("--range applies to the modes with a colour bar (damage, velocity, stress), not --color " +
                           mode->name);
  if (opt.camera_options_given && !mode->style.bonded_continuum)
    throw RenderInputError("--exposure-us, --camera-fps, --sensor-noise, --vignetting and --noise-seed apply to "
                           "--color camera, not --color " + mode->name);
  validateCameraOptions(opt.render.camera);
  const bool beside = !opt.beside.source.empty() || opt.beside.um_per_px != 0 || opt.beside.frame_rate_per_s != 0 ||
                      opt.beside.cutting_speed_m_per_s != 0 || !std::isnan(opt.beside.first_cut_um);
  if (beside) validateBesideOptions(opt.beside);
  if (beside && 2L * opt.render.width_px > 16384)
    throw RenderInputError("--beside doubles the width: --size " + std::to_string(opt.render.width_px) +
                           " wide gives " + std::to_string(2 * opt.render.width_px) + ", more than 16384");
  const FrameRange range = FrameRange::parse(opt.frames);
  if (!opt.movie_path.empty() && !(opt.fps > 0))
    throw RenderInputError("frame rate must be positive, got " + std::to_string(opt.fps));
  io::RunReader reader(path);
  const std::vector<int> frames = range.resolve(reader.frameCount());
  prepareOutputFolder(opt.out_dir);
  // After the output folder exists (the movie often goes into it), before any frame is drawn.
  if (!opt.movie_path.empty()) {
    try {
      checkMovieTarget(opt.movie_path, opt.fps);
    } catch (const MovieError& e) {
      throw RenderInputError(e.what());
    }
  }

  // The camera frames: listed and checked, and the span of the simulated frames matched, before
  // the first frame is drawn. A movie is decoded into a hidden folder removed at the end.
  const fs::path decoded = fs::path(opt.out_dir) / (".beside-frames-" + std::to_string(::getpid()));
  struct RemoveDecoded {
    fs::path path;
    ~RemoveDecoded() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } removeDecoded{decoded};
  std::optional<CameraFrames> cameraFrames;
  BesideOptions besideOpt = opt.beside;
  const double runSpeed = reader.staticData().geometry.cutting_speed_m_per_s;
  if (beside) {
    cameraFrames.emplace(opt.beside.source, decoded.string());
    const double first = reader.readFrame(frames.front()).cut_length_m;
    const double last = frames.size() > 1 ? reader.readFrame(frames.back()).cut_length_m : first;
    if (besideOpt.frame_rate_per_s > 0 && std::isnan(besideOpt.first_cut_um)) besideOpt.first_cut_um = first * 1e6;
    if (besideOpt.frame_rate_per_s > 0) matchCameraFrames({first, last}, cameraFrames->size(), besideOpt, runSpeed);
    else matchCameraFrames(std::vector<double>(frames.size(), first), cameraFrames->size(), besideOpt, runSpeed);
  }

  const auto bonds = reader.readBonds();
  RenderOptions render = opt.render;
  if (render.label.empty()) render.label = incompleteRunLabel(reader);
  FrameRenderer renderer(render);
  if (bonds) renderer.setBonds(&*bonds);
  RenderRunResult result;
  const auto written = [&](const std::string& file) {
    if (file.empty()) return;
    result.frame_files.push_back(file);  // one summary line names the folder, not each file
    if (opt.frame_written) opt.frame_written(file);
  };
  const auto t0 = std::chrono::steady_clock::now();
  // Frames are encoded while the next are drawn: on 2 cores 22-24 frames/s against 11-12 with
  // the encoding in the loop (the default run's 63 frames, 1280x720); 3 writers gave no more.
  BackgroundPngWriter writer(std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8));
  result.frames_asked = static_cast<int>(frames.size());
  std::size_t drawn = 0;
  for (int k : frames) {
    if (opt.stop_requested && opt.stop_requested->load()) {
      result.interrupted = true;
      break;
    }
    const io::FrameState frame = reader.readFrame(k);
    const std::string file = (fs::path(opt.out_dir) / frameFileName(k)).string();
    vtkSmartPointer<vtkImageData> image = renderer.render(reader.staticData(), frame);
    if (cameraFrames) {
      const std::size_t c = besideOpt.frame_rate_per_s > 0
                                ? matchCameraFrames({frame.cut_length_m}, cameraFrames->size(), besideOpt, runSpeed)[0]
                                : drawn;
      const ViewWindow& view = renderer.lastView();
      const std::string caption = "camera: " + fs::path(cameraFrames->files()[c]).filename().string();
      image = composeBeside(image, view.width_um / opt.render.width_px, cameraFrames->read(c), besideOpt.um_per_px,
                            niceScaleBarLength_um(view.width_um), caption);
    }
    ++drawn;
    written(writer.write(image, file));
  }
  for (const std::string& file : writer.finish()) written(file);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!opt.movie_path.empty() && !result.interrupted) {
    writeMovie(result.frame_files, opt.movie_path, opt.fps);
    result.movie_file = opt.movie_path;
  }
  return result;
}

std::vector<std::string> plotRun(const std::string& path, const std::string& out_dir) {
  io::RunReader reader(path);
  prepareOutputFolder(out_dir);
  return writeRunPlots(reader, out_dir);
}

void printColorModes(std::ostream& out) {
  for (const auto& m : colorModes())
    out << std::left << std::setw(10) << m.name << (m.has_legend ? "legend    " : "no legend ")
        << m.description << '\n';
}

// Why a run is incomplete (empty when it is complete): killed before its end, or interrupted.
static std::string whyIncomplete(const std::string& path) {
  const auto summary = io::RunReader(path).readSummary();
  if (!summary) return "it has no /summary (its run was killed before its end)";
  if (summary->status == "interrupted")
    return "its run was interrupted" + (summary->message.empty() ? "" : " (" + summary->message + ")");
  return "";
}

static void warnIfIncomplete(const std::string& path, const std::string& command, std::ostream& err) {
  const std::string why = whyIncomplete(path);
  if (!why.empty())
    err << "chipdem " << command << ": warning: " << path << " is an incomplete run: " << why
        << "; what follows shows the part written, labelled \"" << incompleteRunLabel(io::RunReader(path))
        << "\"\n";
}

ExitCode renderCommand(const std::string& path, const RenderRunOptions& opt, std::ostream& out,
                  std::ostream& err) {
  try {
    warnIfIncomplete(path, "render", err);
    RenderRunResult r = renderRunFrames(path, opt);
    if (r.interrupted) {
      err << "chipdem render: interrupted: " << r.frame_files.size() << " of " << r.frames_asked
          << " frame(s) written into " << opt.out_dir << " (each whole)"
          << (opt.movie_path.empty() ? "" : "; no movie") << '\n';
      return kExitInterrupted;
    }
    out << "rendered " << r.frame_files.size() << " frame(s) into " << opt.out_dir << " ("
        << std::fixed << std::setprecision(2) << r.framesPerSecond() << " frames/s, "
        << opt.render.width_px << "x" << opt.render.height_px << ", colour "
        << opt.render.color_mode << ")\n";
    if (!r.movie_file.empty()) out << "movie: " << r.movie_file << '\n';
    return kExitOk;
  } catch (const std::bad_alloc&) {
    err << "chipdem render: " << notEnoughMemory(path, opt) << '\n';
    return kExitIoError;
  } catch (const io::RunFileError& e) {
    err << "chipdem render: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const RenderInputError& e) {
    err << "chipdem render: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "chipdem render: " << e.what() << '\n';
    return kExitIoError;
  }
}

ExitCode plotCommand(const std::string& path, const std::string& out_dir, std::ostream& out,
                std::ostream& err) {
  try {
    warnIfIncomplete(path, "plot", err);
    auto files = plotRun(path, out_dir);
    if (files.empty()) {
      err << "chipdem plot: " << path << ": no /forces and no /tool/contour to plot\n";
      return kExitBadInput;
    }
    for (const auto& f : files) out << f << '\n';
    return kExitOk;
  } catch (const io::RunFileError& e) {
    err << "chipdem plot: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const RenderInputError& e) {
    err << "chipdem plot: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "chipdem plot: " << e.what() << '\n';
    return kExitIoError;
  }
}

}  // namespace chipdem::render
