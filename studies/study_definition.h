#pragma once
// A study file (TOML, see docs/studies.md): a base scene, a preset, overrides and sweep axes over
// scene keys, combined as a full grid (with further `[[also]]` grids), zipped, or one knob at a time
// around a base point. Parsing checks every key and every value against
// the scene schema (type, range, allowed names) and names file, line and key on any problem.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/key_assignment.h"
#include "studies/study_error.h"

namespace chipdem::studies {

// One scene value set by the study, with where the study file wrote it.
struct StudyValue {
  SceneValue value;
  SourceLocation where;
};

// An axis' `base` or `reference`: which of its values, and where the study file wrote it.
struct AxisMark {
  std::size_t index = 0;  // into StudyAxis::values
  SourceLocation where;
};

struct StudyAxis {
  const KeyDescriptor* key = nullptr;  // from the scene schema
  std::vector<StudyValue> values;      // at least one, each valid for the key
  SourceLocation where;                // of the axis' `key` entry
  // `base`: the value this knob keeps while another one varies (one-at-a-time only). An axis
  // without one is crossed with everything (every case at each of its values).
  std::optional<AxisMark> base;
  // `reference`: the setting (finest, slowest) this axis' accuracy errors are measured against.
  std::optional<AxisMark> reference;
  bool isKnob() const { return base.has_value(); }
};

// `[[also]]`: further cases of a grid, over other values of some axes (e.g. two orientations also
// at a finer preset); the axes it does not name keep all their values.
struct StudyAlso {
  struct AxisValues {
    std::size_t axis = 0;             // into StudyDefinition::axes
    std::vector<StudyValue> values;   // at least one, each valid for the axis' key
  };
  std::vector<AxisValues> named;      // in axis order
  SourceLocation where;               // of the [[also]] table
};

struct StudyOverride {
  const KeyDescriptor* key = nullptr;
  StudyValue value;
};

enum class Combine { kGrid, kZip, kOneAtATime };

struct StudyDefinition {
  std::string origin;                     // the study file as named in messages
  std::string name;                       // `name`, else the file's stem
  std::optional<std::string> scene_file;  // base scene, resolved against the study's folder
  std::optional<StudyValue> preset;       // `preset`
  std::vector<StudyOverride> overrides;   // [overrides], sorted by key (each key once)
  std::vector<StudyAxis> axes;            // [[axis]], in file order
  std::vector<StudyAlso> also;            // [[also]], in file order (grid only)
  Combine combine = Combine::kGrid;
  SourceLocation combine_where;           // of `combine` (the file when not given)

  bool hasAccuracyReference() const;      // some axis names a `reference`
};

// `value` checked against `key` exactly as a scene file's value would be (type, range, allowed
// names). Throws StudyError naming `where`.
StudyValue checkedStudyValue(const KeyDescriptor& key, const SceneValue& value, const SourceLocation& where);

// Whether two values of one key are the same: numbers by value (7 and 7.0), names by text.
bool sameSceneValue(const SceneValue& a, const SceneValue& b);

// Parses study text; `origin` names it in messages, relative `scene` paths are resolved against
// `base_dir`. Throws StudyError.
StudyDefinition parseStudy(std::string_view text, const std::string& origin, const std::string& base_dir);
// Reads and parses a study file. Throws StudyError (also when the file cannot be read).
StudyDefinition loadStudyFile(const std::string& path);

// The numbers of a start/stop/step range, stop included when it falls on a step (within 1e-9
// of a step). Throws StudyError at `where` for a zero step, a step of the wrong sign, or more
// than 10,000 values.
std::vector<double> expandRange(double start, double stop, double step, const SourceLocation& where);

}  // namespace chipdem::studies
