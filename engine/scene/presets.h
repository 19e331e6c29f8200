#pragma once
// Presets choose resolution and the numerics that go with it. They are compiled in (the program
// works uninstalled) as small TOML fragments, applied after the embedded default scene and
// before the user's scene file:
//
//   key                               preview  default  fine
//   specimen.disc_diameter_um           14       7       3.5
//   specimen.clamp_band_um              28      15      15
//   output.frame_interval_us             1       0.5     0.25
//   output.force_sample_interval_us      0.1     0.05    0.025
//   probes.contour_bin_um                4       2       1
//
// "default" restates default.toml's values, so choosing it changes nothing by itself.
#include <string>
#include <vector>

namespace chipdem {

struct PresetDefinition {
  const char* name;
  const char* summary;    // one line for help texts
  const char* toml_text;  // scene-file keys, as in a scene file
};

const std::vector<PresetDefinition>& presetDefinitions();

// {"preview", "default", "fine"}, in order of increasing resolution.
std::vector<std::string> presetNames();

// The preset called `name`, or nullptr.
const PresetDefinition* findPreset(const std::string& name);

}  // namespace chipdem
