#pragma once
// Assembles PNG frames into a movie: `.ogv` with VTK's Theora writer, `.mp4` through the `ffmpeg`
// program when it is installed. Never leaves a partial movie: it writes to a temporary name in
// the target folder and renames on success (the temporary is removed on failure).
#include <stdexcept>
#include <string>
#include <vector>

namespace chipdem::render {

class MovieError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MovieFormat { kOggTheora, kMp4 };

// Checks what can be checked before rendering: known extension (.ogv / .mp4), ffmpeg on PATH for
// .mp4, fps > 0, target folder exists and is writable. Throws MovieError with a clear message.
MovieFormat checkMovieTarget(const std::string& movie_path, double fps);

// `s` quoted for /bin/sh (single quotes).
std::string shellQuote(const std::string& s);

// True when an `ffmpeg` executable is on PATH.
bool ffmpegAvailable();

// Writes the movie from PNG frames (all the same size), in order.
void writeMovie(const std::vector<std::string>& png_frames, const std::string& movie_path,
                double fps);

}  // namespace chipdem::render
