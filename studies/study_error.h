#pragma once
// StudyError: everything wrong with a study definition or its output folder, found before any
// case runs. The message starts with where it is ("sweep.toml:7:10") and names the key, the value
// and what would be valid, like SceneError.
#include <stdexcept>
#include <string>

#include "engine/scene/scene_error.h"

namespace chipdem::studies {

class StudyError : public std::runtime_error {
 public:
  explicit StudyError(const std::string& message) : std::runtime_error(message) {}
  StudyError(const SourceLocation& where, const std::string& problem)
      : std::runtime_error(describeLocation(where) + ": " + problem) {}
};

}  // namespace chipdem::studies
