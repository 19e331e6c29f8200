#include "engine/scene/number_format.h"

#include <charconv>
#include <cmath>

namespace chipdem {

namespace {

std::string toChars(double value, std::chars_format format) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value, format);
  return std::string(buffer, result.ptr);
}

bool looksLikeInteger(const std::string& text) {
  return text.find_first_of(".eE") == std::string::npos;
}

std::string_view withoutLeadingPlus(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  return text;
}

}  // namespace

std::string_view trimBlanks(std::string_view text) {
  const char* blanks = " \t\r\n";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::string formatShortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return std::signbit(value) ? "-0.0" : "0";  // TOML integer -0 loses the sign
  std::string text = toChars(value, std::chars_format::general);
  // An integer literal with more digits than a double holds exactly could overflow TOML's
  // 64-bit integers; scientific notation keeps it a float.
  if (looksLikeInteger(text) && text.size() > 15) text = toChars(value, std::chars_format::scientific);
  return text;
}

std::optional<double> parseWholeDouble(std::string_view text) {
  text = withoutLeadingPlus(trimBlanks(text));
  if (text.empty()) return std::nullopt;
  double value = 0;
  auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<long long> parseWholeInteger(std::string_view text) {
  text = withoutLeadingPlus(trimBlanks(text));
  if (text.empty()) return std::nullopt;
  long long value = 0;
  auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace chipdem
