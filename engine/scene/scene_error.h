#pragma once
// SceneError: everything that is wrong with a scene (syntax, unknown keys, types, ranges,
// inconsistent combinations). The message is complete and meant for the user as it stands:
// "<where>: <key> = <value>: <problem>; <what would be valid>".
#include <stdexcept>
#include <string>

namespace chipdem {

// Where a value came from: a file (with line and column), "--set 'key=value'", a preset, or the
// embedded default scene. line/column are 1-based; 0 when unknown.
struct SourceLocation {
  std::string origin;
  int line = 0;
  int column = 0;
};

// "scene.toml:3:17", or just the origin when the line is unknown.
std::string describeLocation(const SourceLocation& where);

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& message) : std::runtime_error(message) {}
  SceneError(const SourceLocation& where, const std::string& problem)
      : std::runtime_error(describeLocation(where) + ": " + problem) {}
};

}  // namespace chipdem
