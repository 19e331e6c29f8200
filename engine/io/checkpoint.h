#pragma once
// DIR/checkpoint.h5: the complete state of a cutting run between two steps, so that
// `chipdem run --resume DIR` continues bit for bit (docs/run-h5-format.md, "Checkpoint").
// Written to checkpoint.h5.tmp and renamed over the previous one: a kill at any moment leaves
// the previous complete checkpoint.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/integrator/simulation.h"
#include "engine/world/world.h"

namespace chipdem {

// 2: sleep flags, active particle-steps; 3: disc stress; 4: no per-bond outputs of the bond
// phase (it adds them to the discs' sums), the failures (bond, mode, time) as a list, no
// intact-bonded pairs in the pair list; 5: the outflow account; 6: bond damage and the
// fracture account by part; 7: the absorbing sides' dissipation; 8: crushed faces' set;
// 9: chunked datasets with Fletcher32 checksums
inline constexpr long kCheckpointFormatVersion = 9;

// A checkpoint that cannot be used: missing, truncated, corrupted, from another scene or
// another version. The message names the file.
class CheckpointError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// 64-bit FNV-1a, used for the scene text and the state checksum.
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 1469598103934665603ull);
std::uint64_t fnv1a(const std::string& text);
std::string hex64(std::uint64_t v);

struct CheckpointHeader {
  long format_version = kCheckpointFormatVersion;
  std::string program_version;
  std::string scene_hash;  // hex64(fnv1a(resolved_toml))
  std::string resolved_toml, scene_source, preset;
  long step = 0;
  double time_s = 0;
};

// The run loop's accumulators (engine/run/force_sampler.h) and what run.h5 holds of them.
struct RunLoopState {
  double acc_F_c = 0, acc_F_t = 0;  // sums of the current sample interval, N
  long acc_steps = 0;
  double last_F_c = 0, last_F_t = 0, balance_error = 0;
  std::vector<double> series_cut_length_mm, series_F_c, series_F_t;  // for the statistics
  long frames = 0, samples = 0;  // written to run.h5 at the checkpoint
  std::vector<double> frame_times;
  double wall_s = 0;  // wall time spent so far
};

// Writes `path`.tmp then renames it to `path`; throws h5::IoError when it cannot be written.
void writeCheckpoint(const std::string& path, const CheckpointHeader& header, const World& world,
                     const SimulationState& sim, const RunLoopState& loop);
// Throws CheckpointError (missing, not a chipdem checkpoint, other version).
CheckpointHeader readCheckpointHeader(const std::string& path);
// Fills the dynamic state of `world` (built from the same scene) and the two states; throws
// CheckpointError when sizes do not match the world or the checksum does not match.
void readCheckpointState(const std::string& path, World& world, SimulationState& sim,
                         RunLoopState& loop);

}  // namespace chipdem
