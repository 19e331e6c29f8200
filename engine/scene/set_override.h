#pragma once
// `--set key=value`: one scene key changed from the command line, the value read by the key's
// type (number, integer, or name with or without quotes).
#include <string>

#include "engine/scene/key_assignment.h"

namespace chipdem {

struct SetOverride {
  const KeyDescriptor* key;
  SceneValue value;
  SourceLocation where;  // origin "--set 'key=value'"
};

// Parses "key=value". Throws SceneError naming --set and the text for a missing '=', key or
// value, an unknown key (with a suggestion), or a value that does not read as the key's type.
// The range is checked when the override is applied (assignSceneValue).
SetOverride parseSetOverride(const std::string& text);

}  // namespace chipdem
