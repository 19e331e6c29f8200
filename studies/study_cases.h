#pragma once
// The cases of a study: its axes combined (grid, zip or one at a time), each case's scene loaded and validated
// up front (so a bad combination is reported before anything runs), with a readable id.
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/scene_spec.h"
#include "studies/study_definition.h"

namespace chipdem::studies {

struct StudyCase {
  std::string id;
  // The swept (key, value) pairs, in axis order.
  std::vector<std::pair<std::string, SceneValue>> parameters;
  SceneSpec scene;
  std::string resolved_toml;  // printScene(scene): what DIR/cases/<id>/scene.toml holds
};

// The (key, value) assignments of every case, in order: a grid varies the last axis fastest,
// then each [[also]] grid follows (its values for the axes it names, all values of the others);
// a zip takes the i-th value of every axis; one-at-a-time, for each point of the crossed axes
// (those without a base, as a grid), the base case then each knob's other values with the other
// knobs at their base. Every assignment names every axis. One empty assignment when there are
// no axes.
std::vector<std::vector<std::pair<std::string, SceneValue>>> combineAxes(const StudyDefinition& study);

// The "key=value" overrides that turn the base scene into a case (preset, [overrides], axes).
std::vector<std::string> caseOverrides(const StudyDefinition& study,
                                       const std::vector<std::pair<std::string, SceneValue>>& parameters);

// Every case with its loaded scene. Throws StudyError naming the study file, the case and the
// scene problem (an inconsistent combination, a bad base scene) or two cases with one id.
std::vector<StudyCase> expandCases(const StudyDefinition& study);

// The swept keys, in axis order (the summary's parameter columns).
std::vector<std::string> parameterKeys(const StudyDefinition& study);

// The case with `id`, or nullptr.
const StudyCase* findCase(const std::vector<StudyCase>& cases, const std::string& id);

}  // namespace chipdem::studies
