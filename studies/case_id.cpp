#include "studies/case_id.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "engine/scene/number_format.h"

namespace chipdem::studies {

namespace {

const char* kTheta = "specimen.fibre_orientation_deg";
const char* kRake = "tool.rake_angle_deg";
const char* kDepth = "cut.depth_of_cut_mm";
const char* kPreset = "preset";

double numberOf(const SceneValue& value) {
  if (auto* integer = std::get_if<long long>(&value)) return static_cast<double>(*integer);
  return std::get<double>(value);
}

// Orientation: three integer digits, the fraction (if any) in shortest form: 45 -> "045".
std::string thetaText(double deg) {
  const double whole = std::floor(deg);
  char digits[16];
  std::snprintf(digits, sizeof digits, "%03.0f", whole);
  if (whole == deg) return digits;
  const std::string fraction = formatShortest(deg - whole);  // "0.5"
  return std::string(digits) + fraction.substr(fraction.find('.'));
}

// Depth of cut: at least two decimals, more when needed to tell values apart: 0.2 -> "0.20".
std::string depthText(double mm) {
  for (int decimals = 2; decimals < 12; ++decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, mm);
    if (std::stod(text) == mm) return text;
  }
  return formatShortest(mm);
}

std::string safeName(const std::string& text) {
  std::string safe;
  for (char c : text) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') ? c : '-';
  return safe;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text) {
    if (c == separator) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

int namedRank(const std::string& key) {
  if (key == kTheta) return 0;
  if (key == kRake) return 1;
  if (key == kDepth) return 2;
  return 3;
}

}  // namespace

std::string axisAbbreviation(const std::string& dotted_key) {
  if (dotted_key == kTheta) return "theta";
  if (dotted_key == kRake) return "rake";
  if (dotted_key == kDepth) return "doc";
  if (dotted_key == kPreset) return "";  // the preset's name says enough: "theta045_fine"
  const std::vector<std::string> segments = split(dotted_key, '.');
  std::string abbreviation;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i)
    if (!segments[i].empty()) abbreviation += static_cast<char>(std::tolower(static_cast<unsigned char>(segments[i][0])));
  for (const std::string& word : split(segments.back(), '_'))
    if (!word.empty()) abbreviation += static_cast<char>(std::tolower(static_cast<unsigned char>(word[0])));
  return abbreviation;
}

std::string idValue(const std::string& dotted_key, const SceneValue& value) {
  if (auto* name = std::get_if<std::string>(&value)) return safeName(*name);
  const double number = numberOf(value);
  if (dotted_key == kTheta) return thetaText(number);
  if (dotted_key == kDepth) return depthText(number);
  return formatShortest(number);
}

std::string caseId(const std::vector<std::pair<std::string, SceneValue>>& assignments) {
  if (assignments.empty()) return "base";
  std::vector<std::size_t> order(assignments.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return namedRank(assignments[a].first) < namedRank(assignments[b].first);
  });
  std::string id;
  for (std::size_t i : order) {
    if (!id.empty()) id += '_';
    id += axisAbbreviation(assignments[i].first) + idValue(assignments[i].first, assignments[i].second);
  }
  return id;
}

}  // namespace chipdem::studies
