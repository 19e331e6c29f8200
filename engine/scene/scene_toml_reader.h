#pragma once
// Reading scene TOML: syntax errors, then every key of a parsed table walked against the schema
// (unknown keys and tables, wrong types, ranges) and stored into a SceneSpec.
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "engine/scene/key_assignment.h"

namespace chipdem {

// Parses `text`; a syntax error becomes a SceneError "origin:line:col: TOML syntax error: ...".
toml::table parseSceneToml(std::string_view text, const std::string& origin);

// "12", "\"ten\"", "a table", ...: what the user wrote, for messages.
std::string describeNode(const toml::node& node);

// Stores every key of `table` into `spec` (recording where each came from in `origins`).
// Throws SceneError on an unknown key or table (with a suggestion), a wrong type, or a value
// outside its range.
void applySceneTable(const toml::table& table, SceneSpec& spec, KeyOrigins& origins);

// The top-level `preset` key of `table` with its location, if present; a `preset` that is not
// a string is a SceneError. The name itself is not checked here.
struct NamedPreset {
  std::string name;
  SourceLocation where;
};
std::optional<NamedPreset> presetNamedIn(const toml::table& table);

}  // namespace chipdem
