#pragma once
// Helpers of the tests that run whole cuts in process: a run's options in its own folder under
// the build's test_output/, and bit-for-bit equality of two series.
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/run/cutting_run.h"
#include "engine/scene/scene_printer.h"

namespace chipdem::test {

// fresh: the folder emptied first (false: an earlier run's folder, to resume it).
inline RunOptions runOptionsIn(const SceneSpec& scene, const std::string& name, bool fresh = true) {
  const std::filesystem::path dir = std::filesystem::path(CHIPDEM_BINARY_DIR) / "test_output" / name;
  if (fresh) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.resolved_scene_toml = printScene(scene);
  return opt;
}

// Equal bit for bit (NaN included).
inline bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace chipdem::test
