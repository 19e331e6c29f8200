#include "studies/validation_set.h"

#include "embedded_validation_set.h"
#include "studies/study_command_line.h"

namespace chipdem::studies {

namespace {

const std::string kShape =
    "a validation set has an axis over `preset` with one value (the validation preset) and [[also]] cases that "
    "name one other preset (the reference preset), as share/studies/validation.toml";

StudyAxis& presetAxis(StudyDefinition& study) {
  for (StudyAxis& axis : study.axes)
    if (axis.key->key == "preset") {
      if (axis.values.size() != 1)
        throw StudyError(axis.where, "the preset axis has " + std::to_string(axis.values.size()) + " values; " + kShape);
      return axis;
    }
  throw StudyError(SourceLocation{study.origin, 0, 0}, "no axis over `preset`; " + kShape);
}

// Every [[also]]'s preset entry (all naming the same single preset).
std::vector<StudyValue*> referencePresetValues(StudyDefinition& study, std::size_t preset_axis) {
  std::vector<StudyValue*> values;
  for (StudyAlso& also : study.also) {
    StudyValue* value = nullptr;
    for (StudyAlso::AxisValues& named : also.named)
      if (named.axis == preset_axis && named.values.size() == 1) value = &named.values.front();
    if (!value) throw StudyError(also.where, "this [[also]] does not name one preset; " + kShape);
    if (!values.empty() && value->value != values.front()->value)
      throw StudyError(value->where, "the [[also]] tables name different presets; " + kShape);
    values.push_back(value);
  }
  if (values.empty()) throw StudyError(SourceLocation{study.origin, 0, 0}, "no [[also]] cases; " + kShape);
  return values;
}

std::string nameOf(const StudyValue& value) { return std::get<std::string>(value.value); }

StudyValue optionValue(const std::string& option, const std::string& preset) {
  return checkedStudyValue(*findSceneKey("preset"), SceneValue{preset}, SourceLocation{option, 0, 0});
}

StudyDefinition parsedSet(const std::string& file) {
  if (!file.empty()) return loadStudyFile(file);
  return parseStudy(kEmbeddedValidationSet, kBuiltInValidationSet, ".");
}

}  // namespace

ValidationSet loadValidationSet(const ValidationSetOptions& options) {
  ValidationSet set;
  set.study = parsedSet(options.file);
  StudyAxis& axis = presetAxis(set.study);
  const std::size_t axis_index = static_cast<std::size_t>(&axis - set.study.axes.data());
  std::vector<StudyValue*> reference = referencePresetValues(set.study, axis_index);
  if (options.preset) axis.values.front() = optionValue("--preset", *options.preset);
  if (options.reference_preset)
    for (StudyValue* value : reference) *value = optionValue("--reference-preset", *options.reference_preset);
  set.preset = nameOf(axis.values.front());
  set.reference_preset = nameOf(*reference.front());
  if (set.preset == set.reference_preset)
    throw StudyError("the validation preset and the reference preset are both \"" + set.preset +
                     "\"; the convergence criterion compares two resolutions (--preset, --reference-preset)");
  applyCommandLineOverrides(set.study, options.overrides);
  return set;
}

}  // namespace chipdem::studies
