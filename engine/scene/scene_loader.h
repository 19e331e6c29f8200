#pragma once
// Loading a scene: the embedded default scene, then a preset, then the user's scene file, then
// the --set overrides in order; each value checked as it is stored, the combination checked at
// the end. Every problem is a SceneError.
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/key_assignment.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

struct SceneSources {
  // Preset chosen explicitly (e.g. by a --preset option). The preset is the first of: this,
  // the last `--set preset=...`, the scene file's `preset`, the default scene's `preset`.
  std::optional<std::string> preset;
  // Path of the user's scene file.
  std::optional<std::string> scene_file;
  // The scene file's text, when the caller already has it; scene_file then only names it in
  // messages (default name "<scene>").
  std::optional<std::string> scene_text;
  // "key=value" texts of --set, applied in order after the scene file.
  std::vector<std::string> overrides;
};

struct LoadedScene {
  SceneSpec spec;
  KeyOrigins origins;  // where each key got its value
};

SceneSpec loadScene(const SceneSources& sources);
LoadedScene loadSceneWithOrigins(const SceneSources& sources);

// The origin name used for values that come from the embedded default scene.
inline constexpr const char* kEmbeddedDefaultSceneOrigin = "default.toml (embedded)";

}  // namespace chipdem
