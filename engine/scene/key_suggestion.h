#pragma once
// "Did you mean ...": the closest known name to a misspelt one.
#include <optional>
#include <string>
#include <vector>

namespace chipdem {

// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// neighbouring characters each cost 1.
size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `typed`, if it is close enough to be a plausible typo (a distance of
// at most a third of the length, and at least 2 allowed). A candidate with the same last dotted
// component (a key put in the wrong table) also counts as close.
std::optional<std::string> closestName(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace chipdem
