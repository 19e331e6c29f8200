#pragma once
// Storing one value into one scene key: the type and range checks that every source (scene
// file, preset, --set) goes through, and the record of where each key was last set.
#include <map>
#include <string>
#include <variant>

#include "engine/scene/scene_error.h"
#include "engine/scene/scene_schema.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

// A value as read from a source, before it is checked against its key.
using SceneValue = std::variant<long long, double, std::string>;

// Where each key got its current value; `sequence` orders the assignments (later is larger).
struct KeyOrigin {
  SourceLocation where;
  long sequence = 0;
};
using KeyOrigins = std::map<std::string, KeyOrigin>;

// "75", "0.05", "\"beam\"": the value as a scene file would write it.
std::string describeSceneValue(const SceneValue& value);

// Checks `value` against `key` (type, finiteness, range or allowed names), stores it in `spec`
// and records `where` in `origins`. Throws SceneError naming `where`, the key, the value and
// what would be valid.
void assignSceneValue(const KeyDescriptor& key, const SceneValue& value, const SourceLocation& where,
                      SceneSpec& spec, KeyOrigins& origins);

// The SceneError for a value of `key` that is not valid, with the reason ("is out of range").
SceneError invalidValueError(const KeyDescriptor& key, const std::string& value_text, const std::string& reason,
                             const SourceLocation& where);

}  // namespace chipdem
