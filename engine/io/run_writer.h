#pragma once
// Writes run.h5 (docs/run-h5-format.md) incrementally: static data first, then frames and
// samples, flushed after each frame so an interrupted run leaves a readable file.
#include <string>
#include <vector>

#include "engine/io/hdf5_handles.h"
#include "engine/cutting/cutting_setup.h"
#include "engine/cutting/run_summary.h"

namespace chipdem {

// run.h5's format_version: 2 is 1's layout written in HDF5's 1.8 object format (checksummed
// metadata) with every dataset chunked and a Fletcher32 checksum per chunk.
inline constexpr long kRunFormatVersion = 2;

struct SceneRecord {
  std::string resolved_toml, source, preset;
};

struct SampleRecord {
  double time_s, cut_length_mm, F_c_N_per_mm, F_t_N_per_mm;
  Vec2 tool_position;
  EnergySnapshot energy;  // J (per the model's thickness); written per mm of width
  double balance_error;
};

struct SceneMismatch : h5::IoError {
  using h5::IoError::IoError;
};

class RunWriter {
 public:
  // Creates (or truncates) `path`; throws h5::IoError naming the path.
  explicit RunWriter(const std::string& path);
  // Continues an existing run.h5 from a checkpoint: rebuilds it without the frames from index
  // `frames` on and the samples from index `samples` on (written after the checkpoint), and
  // without the end-of-run groups /bonds, /tool/contour and /summary, then reopens it. Throws
  // h5::IoError naming the path, and SceneMismatch when the file holds another scene; both
  // leave the file as it was.
  struct Resume {
    long frames = 0, samples = 0;
    std::vector<double> frame_times;
    double thickness_m = 1;
    std::string resolved_toml;  // must equal /scene/resolved_toml, checked before any change
  };
  RunWriter(const std::string& path, const Resume& resume);
  // /scene/resolved_toml of the file.
  std::string storedScene() const;
  void writeStatic(const SceneRecord& scene, const CuttingSetup& setup, const SceneSpec& spec);
  void addSample(const SampleRecord& s);
  void writeFrame(const World& world, double time_s, long step, double cut_length_m,
                  double F_c, double F_t);
  void writeBonds(const BondArrays& bonds);  // with /failures
  void writeContour(const ContourAccumulator& contour, double duration_s, double thickness_m);
  void writeSummary(const RunSummary& summary);
  void flush();
  long frames() const { return frames_; }
  long samples() const { return samples_; }
  const std::vector<double>& frameTimes() const { return frame_times_; }
  const std::string& path() const { return path_; }

 private:
  void writeFailures(const BondArrays& bonds);
  void flushSamples();
  std::string path_;
  h5::Handle file_;
  long frames_ = 0, samples_ = 0;
  double per_mm_ = 1;  // converts per-thickness quantities to per-mm-of-width
  std::vector<double> frame_times_;
  std::vector<SampleRecord> pending_;
};

// ParaView/VisIt description of the frames of `h5_name` (a path relative to the xdmf file).
void writeXdmf(const std::string& xdmf_path, const std::string& h5_name, long particles,
               const std::vector<double>& frame_times);

}  // namespace chipdem
