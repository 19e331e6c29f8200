#include "engine/scene/presets.h"

namespace chipdem {

namespace {

constexpr const char* kPreviewText = R"toml(
[specimen]
disc_diameter_um = 14
clamp_band_um = 28
[output]
frame_interval_us = 1.0
force_sample_interval_us = 0.1
[probes]
contour_bin_um = 4
)toml";

constexpr const char* kDefaultText = R"toml(
[specimen]
disc_diameter_um = 7
clamp_band_um = 15
[output]
frame_interval_us = 0.5
force_sample_interval_us = 0.05
[probes]
contour_bin_um = 2
)toml";

constexpr const char* kFineText = R"toml(
[specimen]
disc_diameter_um = 3.5
clamp_band_um = 15
[output]
frame_interval_us = 0.25
force_sample_interval_us = 0.025
[probes]
contour_bin_um = 1
)toml";

}  // namespace

const std::vector<PresetDefinition>& presetDefinitions() {
  static const std::vector<PresetDefinition> presets = {
      {"preview", "coarse 14 um discs, sparse output: a quick look in minutes", kPreviewText},
      {"default", "7 um discs: the reference resolution", kDefaultText},
      {"fine", "3.5 um discs, dense output: for converged results (slow)", kFineText},
  };
  return presets;
}

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (const auto& preset : presetDefinitions()) names.push_back(preset.name);
  return names;
}

const PresetDefinition* findPreset(const std::string& name) {
  for (const auto& preset : presetDefinitions()) {
    if (name == preset.name) return &preset;
  }
  return nullptr;
}

}  // namespace chipdem
