#pragma once
// The validation set of `chipdem validate` (docs/validation.md): a study file with an axis over
// `preset` holding one value, the validation preset, and [[also]] cases naming one other preset,
// the reference preset (share/studies/validation.toml, compiled in). Options replace either
// preset and change keys of every case.
#include <optional>
#include <string>
#include <vector>

#include "studies/study_definition.h"

namespace chipdem::studies {

struct ValidationSetOptions {
  std::string file;                            // empty: the built-in set
  std::optional<std::string> preset;           // --preset: replaces the validation preset
  std::optional<std::string> reference_preset; // --reference-preset: replaces the reference preset
  std::vector<std::string> overrides;          // --set KEY=VALUE, every case
};

struct ValidationSet {
  StudyDefinition study;
  std::string preset;            // the validation preset, as applied
  std::string reference_preset;  // the reference preset, as applied
};

// The origin that names the built-in set in messages.
inline constexpr const char* kBuiltInValidationSet = "validation.toml (built in)";

// Loads the set and applies the options. Throws StudyError: a file that is not a study, one
// without the shape above, an unknown preset, the two presets equal, a bad --set.
ValidationSet loadValidationSet(const ValidationSetOptions& options);

}  // namespace chipdem::studies
