#include "render/movie_writer.h"

#include <vtkImageData.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace chipdem::render {

namespace fs = std::filesystem;

namespace {
std::string lowerExtension(const std::string& p) {
  std::string e = fs::path(p).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}


// Removes a path on scope exit unless released (the "no partial movie" guarantee).
struct RemoveOnExit {
  fs::path path;
  bool armed = true;
  ~RemoveOnExit() {
    if (!armed) return;
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path temporaryName(const fs::path& target) {
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  return dir / ("." + target.stem().string() + ".partial-" + std::to_string(::getpid()) +
                target.extension().string());
}

void writeOgv(const std::vector<std::string>& frames, const fs::path& tmp, double fps) {
  auto writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
  writer->SetFileName(tmp.string().c_str());
  writer->SetRate(static_cast<int>(std::max(1.0, fps + 0.5)));
  writer->SetQuality(2);
  writer->SetSubsampling(0);
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  int w = -1, h = -1;
  bool started = false;
  for (const auto& f : frames) {
    if (!reader->CanReadFile(f.c_str())) throw MovieError(f + ": not a readable PNG frame");
    reader->SetFileName(f.c_str());
    reader->Update();
    vtkImageData* img = reader->GetOutput();
    int* dims = img->GetDimensions();
    if (reader->GetErrorCode() != 0 || dims[0] <= 0)
      throw MovieError(f + ": cannot read frame for the movie");
    if (w < 0) {
      w = dims[0];
      h = dims[1];
    } else if (dims[0] != w || dims[1] != h) {
      throw MovieError(f + ": frame size differs from the first frame's");
    }
    writer->SetInputData(img);
    if (!started) {
      writer->Start();
      started = true;
    }
    writer->Write();
    if (writer->GetError()) throw MovieError(tmp.string() + ": Theora encoding failed");
  }
  writer->End();
  if (writer->GetError()) throw MovieError(tmp.string() + ": Theora encoding failed");
}

void writeMp4(const std::vector<std::string>& frames, const fs::path& tmp, double fps) {
  // ffmpeg wants a numbered sequence: link the frames as seq_000000.png... in a temporary folder.
  fs::path seq = tmp.string() + ".frames";
  RemoveOnExit cleanSeq{seq};
  fs::create_directories(seq);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "seq_%06zu.png", i);
    std::error_code ec;
    fs::create_symlink(fs::absolute(frames[i]), seq / name, ec);
    if (ec) fs::copy_file(frames[i], seq / name);
  }
  std::ostringstream cmd;
  cmd << "ffmpeg -hide_banner -loglevel error -nostdin -y -framerate " << fps << " -i "
      << shellQuote((seq / "seq_%06d.png").string())
      << " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -f mp4 "
      << shellQuote(tmp.string());
  const int rc = std::system(cmd.str().c_str());
  if (rc != 0) throw MovieError(tmp.string() + ": ffmpeg failed (exit status " + std::to_string(rc) + ")");
}
}  // namespace

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool ffmpegAvailable() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    fs::path p = fs::path(dir) / "ffmpeg";
    if (::access(p.c_str(), X_OK) == 0) return true;
  }
  return false;
}

MovieFormat checkMovieTarget(const std::string& movie_path, double fps) {
  if (!(fps > 0) || fps > 1000)
    throw MovieError("frame rate must be in (0, 1000] frames per second, got " + std::to_string(fps));
  const std::string ext = lowerExtension(movie_path);
  MovieFormat fmt;
  if (ext == ".ogv" || ext == ".ogg") fmt = MovieFormat::kOggTheora;
  else if (ext == ".mp4") fmt = MovieFormat::kMp4;
  else
    throw MovieError(movie_path + ": unknown movie format \"" + ext +
                     "\" (use .ogv, written by VTK's Theora writer, or .mp4, through ffmpeg)");
  if (fmt == MovieFormat::kMp4 && !ffmpegAvailable())
    throw MovieError(movie_path + ": .mp4 needs the `ffmpeg` program, which is not on PATH "
                                  "(install it, e.g. `apt-get install ffmpeg`, or write .ogv)");
  fs::path dir = fs::path(movie_path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir))
    throw MovieError(movie_path + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw MovieError(movie_path + ": folder " + dir.string() + " is not writable");
  return fmt;
}

void writeMovie(const std::vector<std::string>& frames, const std::string& movie_path, double fps) {
  const MovieFormat fmt = checkMovieTarget(movie_path, fps);
  if (frames.empty()) throw MovieError(movie_path + ": no frames to assemble");
  const fs::path target(movie_path);
  const fs::path tmp = temporaryName(target);
  RemoveOnExit cleanTmp{tmp};
  if (fmt == MovieFormat::kOggTheora) writeOgv(frames, tmp, fps);
  else writeMp4(frames, tmp, fps);
  std::error_code ec;
  if (!fs::exists(tmp) || fs::file_size(tmp, ec) == 0)
    throw MovieError(movie_path + ": encoder produced no output");
  fs::rename(tmp, target, ec);
  if (ec) throw MovieError(movie_path + ": cannot rename the finished movie into place: " + ec.message());
  cleanTmp.armed = false;
}

}  // namespace chipdem::render
