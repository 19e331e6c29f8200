#include "engine/scene/scene_error.h"

namespace chipdem {

std::string describeLocation(const SourceLocation& where) {
  if (where.line <= 0) return where.origin;
  std::string text = where.origin + ":" + std::to_string(where.line);
  if (where.column > 0) text += ":" + std::to_string(where.column);
  return text;
}

}  // namespace chipdem
