#pragma once
// Readable, deterministic case ids: `theta045_rake10_doc0.20` for the three named axes
// (fibre orientation, rake angle, depth of cut, always in that order), then the other axes in
// study order, each as an abbreviation of its key followed by the value.
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/key_assignment.h"

namespace chipdem::studies {

// "theta", "rake", "doc" for the named keys, "" for `preset` (its value names it); otherwise
// the first letter of each table and of each word of the leaf: "tool.edge_radius_um" -> "teru",
// "bonds.matrix.tensile_strength_MPa" -> "bmtsm".
std::string axisAbbreviation(const std::string& dotted_key);

// The value as it appears in an id: theta with three integer digits ("045", "022.5"),
// depth of cut with at least two decimals ("0.20"), other numbers in shortest form, names with
// characters other than [A-Za-z0-9.+-] replaced by '-'.
std::string idValue(const std::string& dotted_key, const SceneValue& value);

// The id of one case from its (key, value) assignments; "base" when there are none.
std::string caseId(const std::vector<std::pair<std::string, SceneValue>>& assignments);

}  // namespace chipdem::studies
