#pragma once
// `--set KEY=VALUE` for a whole study: one scene key changed in every case, as `chipdem run
// --set` changes it in one run. It replaces the study's [overrides] entry for that key or adds
// one; a swept key cannot be set (its axis gives every case its value).
#include <string>
#include <vector>

#include "studies/study_definition.h"

namespace chipdem::studies {

// Applies each "key=value" in order. Throws StudyError naming the --set text: a malformed text,
// an unknown key, a value of the wrong type or out of range, or a key an axis sweeps.
void applyCommandLineOverrides(StudyDefinition& study, const std::vector<std::string>& texts);

}  // namespace chipdem::studies
