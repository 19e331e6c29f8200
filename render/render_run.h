#pragma once
// Whole-run entry points used by `chipdem render`, `chipdem plot` and `chipdem run --render`.
#include <atomic>
#include <iosfwd>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/beside.h"
#include "cli/exit_codes.h"
#include "render/frame_renderer.h"

namespace chipdem::render {

// --frames: "all", "K", or "first:last[:step]" (inclusive; `last` may be empty = last frame).
struct FrameRange {
  int first = 0;
  int last = -1;  // -1: the last stored frame
  int step = 1;
  // Throws RenderInputError on bad syntax, negative numbers, step <= 0 or last < first.
  static FrameRange parse(const std::string& text);
  // Frame indices for a file with `count` frames; throws RenderInputError when none fall inside.
  std::vector<int> resolve(int count) const;
};

// --size "WxH" (e.g. 1280x720); throws RenderInputError for bad syntax or a zero/negative size.
void parseImageSize(const std::string& text, int& width_px, int& height_px);

// --range "MIN:MAX" (MIN < MAX, finite); throws RenderInputError for bad syntax or order.
std::pair<double, double> parseScalarRange(const std::string& text);

// The output folder cannot be created or written (exit 4, as for every command).
class OutputFolderError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RenderRunOptions {
  std::string out_dir;            // created if missing; must be writable
  std::string frames = "all";     // FrameRange syntax
  RenderOptions render;           // size, colour mode, framing, overlays
  std::string movie_path;         // empty: no movie; .ogv or .mp4
  double fps = 25;                // movie frame rate
  std::ostream* log = nullptr;    // progress lines (null: quiet)
  // Set (SIGINT, SIGTERM): no frame is begun after it; the frames begun are finished, no movie.
  const std::atomic<bool>* stop_requested = nullptr;
  // Called with each frame's path once it is written (null: none).
  std::function<void(const std::string&)> frame_written;
  // The user named a camera option (--exposure-us, --camera-fps, --sensor-noise, --vignetting,
  // --noise-seed): an error with another colour mode.
  bool camera_options_given = false;
  // --beside: the user's camera frames beside the simulated ones (source empty: none). The
  // frames written are then the pairs, and so is the movie.
  BesideOptions beside;
};

struct RenderRunResult {
  std::vector<std::string> frame_files;
  std::string movie_file;  // empty when no movie was asked for
  double seconds = 0;      // wall time of the rendering (without the movie)
  int frames_asked = 0;    // the range's frames; more than frame_files when interrupted
  bool interrupted = false;
  double framesPerSecond() const { return seconds > 0 ? frame_files.size() / seconds : 0; }
};

// Renders DIR/frame_NNNNNN.png for the chosen frames of a run file and, when asked, assembles the
// movie. Everything that can be checked is checked before the first frame is drawn.
// Throws io::RunFileError (missing/foreign/broken file), RenderInputError (no frames, bad range,
// unknown colour mode, bad size, movie format or ffmpeg missing), OutputFolderError (the
// folder cannot be created or written), MovieError
// (encoding failed; no partial movie is left) or std::runtime_error (a frame could not be written).
RenderRunResult renderRunFrames(const std::string& run_h5_path, const RenderRunOptions& options);

// `chipdem plot`: forces and tool-contour plots (PNG + CSV) into out_dir; returns files written.
std::vector<std::string> plotRun(const std::string& run_h5_path, const std::string& out_dir);

// Prints the colour-mode registry (name, legend, description), one mode a line.
void printColorModes(std::ostream& out);

// The command behaviours with their exit codes (cli/exit_codes.h: ok, bad input, could not write
// outputs, interrupted: the frames written are whole and listed, no movie),
// messages on `err`. The app's CLI parsing calls these; tests call them in-process.
ExitCode renderCommand(const std::string& run_h5_path, const RenderRunOptions& options,
                       std::ostream& out, std::ostream& err);
ExitCode plotCommand(const std::string& run_h5_path, const std::string& out_dir, std::ostream& out,
                     std::ostream& err);

}  // namespace chipdem::render
