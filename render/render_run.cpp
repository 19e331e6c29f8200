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

  const auto bonds = reader.readBonds();
  FrameRenderer renderer(opt.render);
  if (bonds) renderer.setBonds(&*bonds);
  RenderRunResult result;
  const auto written = [&](const std::string& file) {
    if (file.empty()) return;
    result.frame_files.push_back(file);
    if (opt.log) *opt.log << "  " << file << '\n';
  };
  const auto t0 = std::chrono::steady_clock::now();
  // Frames are encoded while the next are drawn: on 2 cores 22-24 frames/s against 11-12 with
  // the encoding in the loop (the default run's 63 frames, 1280x720); 3 writers gave no more.
  BackgroundPngWriter writer(std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8));
  result.frames_asked = static_cast<int>(frames.size());
  for (int k : frames) {
    if (opt.stop_requested && opt.stop_requested->load()) {
      result.interrupted = true;
      break;
    }
    const io::FrameState frame = reader.readFrame(k);
    const std::string file = (fs::path(opt.out_dir) / frameFileName(k)).string();
    written(writer.write(renderer.render(reader.staticData(), frame), file));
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
        << "; what follows shows the part written\n";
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
