#include "engine/scene/key_suggestion.h"

#include <algorithm>

namespace chipdem {

namespace {

std::string lastComponent(const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

size_t plausibleTypoDistance(const std::string& typed) { return std::max<size_t>(2, typed.size() / 3); }

// The distance, or `limit` when it is `limit` or more (three rolling rows; a row whose every
// entry has reached the limit ends it).
size_t boundedEditDistance(const std::string& a, const std::string& b, size_t limit) {
  const size_t n = a.size(), m = b.size();
  std::vector<size_t> before(m + 1), previous(m + 1), row(m + 1);
  for (size_t j = 0; j <= m; ++j) previous[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    row[0] = i;
    size_t lowest = row[0];
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
      lowest = std::min(lowest, row[j]);
    }
    if (lowest >= limit) return limit;
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return std::min(previous[m], limit);
}

}  // namespace

size_t editDistance(const std::string& a, const std::string& b) {
  return boundedEditDistance(a, b, static_cast<size_t>(-1));
}

std::optional<std::string> closestName(const std::string& typed, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  size_t best_distance = plausibleTypoDistance(typed) + 1;
  for (const auto& candidate : candidates) {
    // The distance is at least the difference in length: a long garbage key costs nothing.
    const size_t gap = typed.size() > candidate.size() ? typed.size() - candidate.size() : candidate.size() - typed.size();
    if (gap >= best_distance) continue;
    const size_t distance = boundedEditDistance(typed, candidate, best_distance);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  if (best) return best;
  const std::string leaf = lastComponent(typed);
  for (const auto& candidate : candidates) {
    if (lastComponent(candidate) == leaf) return candidate;
  }
  return std::nullopt;
}

}  // namespace chipdem
