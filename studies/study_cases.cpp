#include "studies/study_cases.h"

#include <map>

#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"
#include "studies/case_id.h"

namespace chipdem::studies {

namespace {

using Assignment = std::vector<std::pair<std::string, SceneValue>>;

void gridFrom(const std::vector<const StudyAxis*>& axes, std::size_t axis, Assignment& prefix,
              std::vector<Assignment>& out) {
  if (axis == axes.size()) {
    out.push_back(prefix);
    return;
  }
  for (const StudyValue& value : axes[axis]->values) {
    prefix.emplace_back(axes[axis]->key->key, value.value);
    gridFrom(axes, axis + 1, prefix, out);
    prefix.pop_back();
  }
}

std::vector<Assignment> grid(const std::vector<const StudyAxis*>& axes) {
  std::vector<Assignment> out;
  Assignment prefix;
  gridFrom(axes, 0, prefix, out);
  return out;
}

// An [[also]] grid: its values for the axes it names, every value of the others.
std::vector<Assignment> alsoGrid(const StudyDefinition& study, const StudyAlso& also) {
  std::vector<StudyAxis> axes = study.axes;
  for (const StudyAlso::AxisValues& named : also.named) axes[named.axis].values = named.values;
  std::vector<const StudyAxis*> pointers;
  for (const StudyAxis& axis : axes) pointers.push_back(&axis);
  return grid(pointers);
}

// The grid of the axes, then each [[also]] grid in file order.
std::vector<Assignment> gridWithAlso(const StudyDefinition& study) {
  std::vector<const StudyAxis*> axes;
  for (const StudyAxis& axis : study.axes) axes.push_back(&axis);
  std::vector<Assignment> out = grid(axes);
  for (const StudyAlso& also : study.also) {
    const std::vector<Assignment> more = alsoGrid(study, also);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

std::vector<Assignment> zipped(const StudyDefinition& study) {
  std::vector<Assignment> out(study.axes.front().values.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    for (const StudyAxis& axis : study.axes) out[i].emplace_back(axis.key->key, axis.values[i].value);
  return out;
}

// For each point of the crossed axes (a grid): the base case (every knob at its base), then
// each knob's other values in file order, the other knobs at their base.
std::vector<Assignment> oneAtATime(const StudyDefinition& study) {
  std::vector<const StudyAxis*> crossed;
  for (const StudyAxis& axis : study.axes)
    if (!axis.isKnob()) crossed.push_back(&axis);
  std::vector<Assignment> out;
  for (const Assignment& point : grid(crossed)) {
    Assignment base;
    std::size_t next_crossed = 0;
    for (const StudyAxis& axis : study.axes)
      base.push_back(axis.isKnob() ? std::make_pair(axis.key->key, axis.values[axis.base->index].value)
                                   : point[next_crossed++]);
    out.push_back(base);
    for (std::size_t k = 0; k < study.axes.size(); ++k) {
      const StudyAxis& knob = study.axes[k];
      if (!knob.isKnob()) continue;
      for (std::size_t i = 0; i < knob.values.size(); ++i) {
        if (i == knob.base->index) continue;
        out.push_back(base);
        out.back()[k].second = knob.values[i].value;
      }
    }
  }
  return out;
}

// One at a time, a case is named by the crossed axes and the one knob off its base ("_base"
// when none is): the knobs at their base would only repeat the same values in every id.
std::string idOf(const StudyDefinition& study, const Assignment& parameters) {
  if (study.combine != Combine::kOneAtATime) return caseId(parameters);
  Assignment named;
  bool off_base = false;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const StudyAxis& axis = study.axes[a];
    const bool at_base = axis.isKnob() && axis.values[axis.base->index].value == parameters[a].second;
    if (!at_base) named.push_back(parameters[a]);
    off_base = off_base || (axis.isKnob() && !at_base);
  }
  if (off_base) return caseId(named);
  return named.empty() ? "base" : caseId(named) + "_base";
}

std::string overrideText(const std::string& key, const SceneValue& value) {
  return key + "=" + describeSceneValue(value);
}

std::string describeParameters(const Assignment& parameters) {
  std::string text;
  for (const auto& [key, value] : parameters) text += (text.empty() ? "" : ", ") + key + " = " + describeSceneValue(value);
  return text;
}

SourceLocation studyLocation(const StudyDefinition& study) {
  if (!study.axes.empty()) return study.axes.front().where;
  return SourceLocation{study.origin, 0, 0};
}

// Scene messages name an override by its --set text; say where the study file wrote it instead.
std::string withStudyLocations(std::string message, const StudyDefinition& study, const Assignment& parameters) {
  std::vector<std::pair<std::string, SourceLocation>> places;
  if (study.preset) places.emplace_back(overrideText("preset", study.preset->value), study.preset->where);
  for (const StudyOverride& o : study.overrides) places.emplace_back(overrideText(o.key->key, o.value.value), o.value.where);
  auto placeValues = [&](std::size_t a, const std::vector<StudyValue>& values) {
    for (const StudyValue& v : values)
      if (a < parameters.size() && v.value == parameters[a].second)
        places.emplace_back(overrideText(parameters[a].first, v.value), v.where);
  };
  for (std::size_t a = 0; a < study.axes.size(); ++a) placeValues(a, study.axes[a].values);
  for (const StudyAlso& also : study.also)
    for (const StudyAlso::AxisValues& named : also.named) placeValues(named.axis, named.values);
  for (const auto& [text, where] : places) {
    const std::string from = "--set '" + text + "'", to = describeLocation(where);
    for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
      message.replace(at, from.size(), to);
  }
  return message;
}

StudyCase loadCase(const StudyDefinition& study, const Assignment& parameters) {
  StudyCase c;
  c.id = idOf(study, parameters);
  c.parameters = parameters;
  SceneSources sources;
  sources.scene_file = study.scene_file;
  sources.overrides = caseOverrides(study, parameters);
  try {
    c.scene = loadScene(sources);
  } catch (const SceneError& error) {
    throw StudyError(study.origin + ": case " + c.id + " (" + describeParameters(parameters) +
                     "): " + withStudyLocations(error.what(), study, parameters));
  }
  c.resolved_toml = printScene(c.scene);
  return c;
}

}  // namespace

std::vector<Assignment> combineAxes(const StudyDefinition& study) {
  if (study.axes.empty()) return {Assignment{}};
  if (study.combine == Combine::kZip) return zipped(study);
  if (study.combine == Combine::kOneAtATime) return oneAtATime(study);
  return gridWithAlso(study);
}

std::vector<std::string> caseOverrides(const StudyDefinition& study, const Assignment& parameters) {
  std::vector<std::string> overrides;
  // Through --set, the study's preset beats the base scene file's own `preset`.
  if (study.preset) overrides.push_back(overrideText("preset", study.preset->value));
  for (const StudyOverride& override_ : study.overrides) overrides.push_back(overrideText(override_.key->key, override_.value.value));
  for (const auto& [key, value] : parameters) overrides.push_back(overrideText(key, value));
  return overrides;
}

std::vector<StudyCase> expandCases(const StudyDefinition& study) {
  std::vector<StudyCase> cases;
  std::map<std::string, std::string> ids;  // id -> parameters
  for (const Assignment& parameters : combineAxes(study)) {
    StudyCase c = loadCase(study, parameters);
    auto [it, fresh] = ids.emplace(c.id, describeParameters(parameters));
    if (!fresh)
      throw StudyError(studyLocation(study), "two cases have the id " + c.id + " (" + it->second + ") and (" +
                                                 describeParameters(parameters) + "); axis values must be distinct");
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<std::string> parameterKeys(const StudyDefinition& study) {
  std::vector<std::string> keys;
  for (const StudyAxis& axis : study.axes) keys.push_back(axis.key->key);
  return keys;
}

const StudyCase* findCase(const std::vector<StudyCase>& cases, const std::string& id) {
  for (const StudyCase& c : cases)
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace chipdem::studies
