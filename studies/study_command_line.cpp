#include "studies/study_command_line.h"

#include <algorithm>

#include "engine/scene/set_override.h"

namespace chipdem::studies {

namespace {

SetOverride parsed(const std::string& text) {
  try {
    return parseSetOverride(text);
  } catch (const SceneError& error) {
    throw StudyError(error.what());
  }
}

void refuseSweptKey(const StudyDefinition& study, const SetOverride& set) {
  for (const StudyAxis& axis : study.axes)
    if (axis.key == set.key)
      throw StudyError(set.where, set.key->key + " is swept by the axis at " + describeLocation(axis.where) +
                                      "; --set changes keys every case shares");
}

}  // namespace

void applyCommandLineOverrides(StudyDefinition& study, const std::vector<std::string>& texts) {
  for (const std::string& text : texts) {
    const SetOverride set = parsed(text);
    refuseSweptKey(study, set);
    StudyOverride entry{set.key, checkedStudyValue(*set.key, set.value, set.where)};
    auto it = std::find_if(study.overrides.begin(), study.overrides.end(),
                           [&](const StudyOverride& o) { return o.key == set.key; });
    if (it != study.overrides.end()) {
      *it = entry;
      continue;
    }
    study.overrides.push_back(entry);
    std::sort(study.overrides.begin(), study.overrides.end(),
              [](const StudyOverride& a, const StudyOverride& b) { return a.key->key < b.key->key; });
  }
}

}  // namespace chipdem::studies
