#pragma once
// JSON values as text, for the report.json files (compare, validate).
#include <string>

namespace chipdem::studies {

// A quoted, escaped JSON string.
std::string jsonString(const std::string& text);
// The number in shortest round-trip form (the same double when read back); null when not finite.
std::string jsonNumber(double value);

}  // namespace chipdem::studies
