#pragma once
// The resolved scene as TOML: every key, grouped by table, each with its description; numbers in
// their shortest round-trip form, so loading the text gives back the identical SceneSpec.
#include <string>

#include "engine/scene/scene_spec.h"

namespace chipdem {

std::string printScene(const SceneSpec& spec);

}  // namespace chipdem
