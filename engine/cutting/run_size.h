#pragma once
// How big a cutting run is (discs, bonds, steps, memory, an estimate of its wall time) and the
// limits above which `chipdem run` refuses it unless asked (--allow-large): a unit slip such as
// a cut length of 300 mm would otherwise start a run of weeks or exhaust the memory.
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/scene/scene_spec.h"

namespace chipdem {

struct CuttingSetup;

struct RunSizeLimits {
  double max_discs = 1e6;
  double max_steps = 1e7;
  double max_memory_share = 0.5;  // of the machine's physical memory
};

struct RunSize {
  double discs = 0, bonds = 0, steps = 0;  // double: an estimate before the build may overflow any integer
  double memory_bytes = 0;
  double wall_s = 0;  // at kEstimatedParticleStepsPerSecond per thread
  bool estimated = false;  // from the scene's geometry, before the workpiece is built
};

// A rate a little below this project's measured throughput (docs/performance.md), so that the
// estimate errs long.
inline constexpr double kEstimatedParticleStepsPerSecond = 10e6;
// What a disc costs with its bonds, pairs and output buffers (peak RSS 0.3-0.9 KB measured).
inline constexpr double kBytesPerDisc = 1024;
// Disc indices are 32-bit: no run can hold more, --allow-large or not.
inline constexpr double kMaxIndexableDiscs = 2147483647.0;

// The size a scene will have, from its workpiece's area, before anything is built.
RunSize estimateRunSize(const SceneSpec& scene, int threads);
// The size of a built setup.
RunSize measureRunSize(const CuttingSetup& setup, int threads);

// "1,644 discs, 4,500 bonds, 31,000 steps, about 5 MB, estimated wall time 6 s".
std::string describeRunSize(const RunSize& size);

// The machine's physical memory, bytes (0 when unknown).
double machineMemoryBytes();

class RunTooLarge : public std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Throws RunTooLarge naming the numbers and the limits exceeded (and the scene keys that set
// the workpiece's size) when `size` exceeds `limits`, or, limits or not, when it cannot be held
// at all. `limits` empty: only the second check.
void checkRunSize(const RunSize& size, const SceneSpec& scene, const std::optional<RunSizeLimits>& limits,
                  double machine_memory_bytes);

}  // namespace chipdem
