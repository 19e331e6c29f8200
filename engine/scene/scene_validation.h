#pragma once
// Whole-scene checks: every key inside its range, and combinations of keys that only make
// sense together (the tool wedge must not vanish, the cut must be deeper than one disc, ...).
#include "engine/scene/key_assignment.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

// Throws SceneError for the first key outside its range. `origins`, when given, adds where the
// value was set.
void checkSceneRanges(const SceneSpec& spec, const KeyOrigins* origins = nullptr);

// Throws SceneError for the first inconsistent combination, naming the keys involved, their
// values and where each was set (the message starts at the location of the latest of them).
void checkSceneConsistency(const SceneSpec& spec, const KeyOrigins* origins = nullptr);

// Both of the above: for a SceneSpec built or changed in code.
void validateScene(const SceneSpec& spec, const KeyOrigins* origins = nullptr);

}  // namespace chipdem
