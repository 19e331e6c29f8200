#include "studies/study_definition.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "engine/scene/key_suggestion.h"
#include "engine/scene/number_format.h"
#include "engine/scene/scene_toml_reader.h"

namespace chipdem::studies {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopLevelKeys = {"name", "description", "scene", "preset",
                                                "combine", "overrides", "axis", "also"};
const std::vector<std::string> kAxisKeys = {"key", "values", "start", "stop", "step", "base", "reference"};

SourceLocation locationOf(const toml::source_region& region, const std::string& origin) {
  return SourceLocation{region.path ? *region.path : origin, static_cast<int>(region.begin.line),
                        static_cast<int>(region.begin.column)};
}


std::string listOf(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

[[noreturn]] void throwUnknown(const std::string& what, const std::string& key, const toml::node& value,
                               const std::vector<std::string>& valid, const SourceLocation& where) {
  std::string message = "unknown " + what + " '" + key + "' (= " + describeNode(value) + ")";
  if (auto suggestion = closestName(key, valid)) message += "; did you mean '" + *suggestion + "'?";
  throw StudyError(where, message + "; valid keys: " + listOf(valid));
}

std::vector<std::string> allSceneKeys() {
  std::vector<std::string> names;
  for (const auto& descriptor : sceneSchema()) names.push_back(descriptor.key);
  return names;
}

const KeyDescriptor& sceneKeyAt(const std::string& dotted, const SourceLocation& where, const std::string& role) {
  if (const KeyDescriptor* descriptor = findSceneKey(dotted)) return *descriptor;
  std::string message = role + " over unknown scene key '" + dotted + "'";
  if (auto suggestion = closestName(dotted, allSceneKeys())) message += "; did you mean '" + *suggestion + "'?";
  throw StudyError(where, message + " (chipdem run --print-scene lists every key)");
}

// The node's value checked against the scene key (type, finiteness, range, allowed names),
// exactly as a scene file's value would be.
StudyValue checkedValue(const KeyDescriptor& key, const SceneValue& value, const SourceLocation& where) {
  SceneSpec scratch;
  KeyOrigins origins;
  try {
    assignSceneValue(key, value, where, scratch, origins);
  } catch (const SceneError& error) {
    throw StudyError(error.what());
  }
  return StudyValue{value, where};
}

StudyValue checkedNode(const KeyDescriptor& key, const toml::node& node, const std::string& origin) {
  const SourceLocation where = locationOf(node.source(), origin);
  if (auto* integer = node.as_integer()) return checkedValue(key, SceneValue{static_cast<long long>(integer->get())}, where);
  if (auto* real = node.as_floating_point()) return checkedValue(key, SceneValue{real->get()}, where);
  if (auto* text = node.as_string()) return checkedValue(key, SceneValue{text->get()}, where);
  // Flag keys take their values as the names "true" / "false", as scene files do.
  if (auto* flag = node.as_boolean()) return checkedValue(key, SceneValue{std::string(flag->get() ? "true" : "false")}, where);
  throw StudyError(where, key.key + " = " + describeNode(node) + " has the wrong type; expected " + key.describeValid());
}

const toml::node& requiredEntry(const toml::table& table, const char* name, const SourceLocation& where,
                                const std::string& what) {
  const toml::node* node = table.get(name);
  if (!node) throw StudyError(where, what + " has no '" + name + "'");
  return *node;
}

double numberAt(const toml::node& node, const std::string& name, const std::string& origin) {
  if (auto* integer = node.as_integer()) return static_cast<double>(integer->get());
  if (auto* real = node.as_floating_point()) return real->get();
  throw StudyError(locationOf(node.source(), origin),
                   "axis " + name + " = " + describeNode(node) + " is not a number");
}

// A value computed from a range, as the key's type wants it (integers for integer keys).
SceneValue rangeValue(const KeyDescriptor& key, double number) {
  if (key.type == KeyType::Integer && std::nearbyint(number) == number)
    return SceneValue{static_cast<long long>(number)};
  return SceneValue{number};
}

std::vector<StudyValue> rangeValues(const KeyDescriptor& key, const toml::table& axis, const std::string& origin) {
  const SourceLocation where = locationOf(axis.source(), origin);
  if (axis.get("values")) throw StudyError(where, "axis over " + key.key + " has both 'values' and a start/stop/step range; use one");
  const double start = numberAt(requiredEntry(axis, "start", where, "axis range over " + key.key), "start", origin);
  const double stop = numberAt(requiredEntry(axis, "stop", where, "axis range over " + key.key), "stop", origin);
  const toml::node& step_node = requiredEntry(axis, "step", where, "axis range over " + key.key);
  const SourceLocation step_where = locationOf(step_node.source(), origin);
  std::vector<StudyValue> values;
  for (double number : expandRange(start, stop, numberAt(step_node, "step", origin), step_where))
    values.push_back(checkedValue(key, rangeValue(key, number), step_where));
  return values;
}

std::vector<StudyValue> listValues(const KeyDescriptor& key, const toml::node& node, const std::string& origin) {
  const toml::array* array = node.as_array();
  if (!array) throw StudyError(locationOf(node.source(), origin), "axis values = " + describeNode(node) + " is not an array");
  if (array->empty()) throw StudyError(locationOf(node.source(), origin), "axis over " + key.key + " has an empty 'values' list");
  std::vector<StudyValue> values;
  for (const toml::node& element : *array) values.push_back(checkedNode(key, element, origin));
  return values;
}

void checkAxisKeys(const toml::table& axis, const std::string& origin) {
  for (auto&& [name, node] : axis) {
    const std::string text(name.str());
    if (std::find(kAxisKeys.begin(), kAxisKeys.end(), text) == kAxisKeys.end())
      throwUnknown("axis key", text, node, kAxisKeys, locationOf(name.source(), origin));
  }
}

// `base` or `reference`: a value of the key that must be one of the axis' values.
std::optional<AxisMark> markedValue(const toml::table& axis, const char* name, const StudyAxis& result,
                                       const std::string& origin) {
  const toml::node* node = axis.get(name);
  if (!node) return std::nullopt;
  const StudyValue value = checkedNode(*result.key, *node, origin);
  for (std::size_t i = 0; i < result.values.size(); ++i)
    if (sameSceneValue(result.values[i].value, value.value)) return AxisMark{i, value.where};
  std::string listed;
  for (const StudyValue& v : result.values) listed += (listed.empty() ? "" : ", ") + describeSceneValue(v.value);
  throw StudyError(value.where, std::string(name) + " = " + describeSceneValue(value.value) + " of the axis over " +
                                    result.key->key + " is not one of its values (" + listed + ")");
}

StudyAxis parseAxis(const toml::node& node, const std::string& origin) {
  const toml::table* axis = node.as_table();
  if (!axis) throw StudyError(locationOf(node.source(), origin), "each [[axis]] must be a table");
  checkAxisKeys(*axis, origin);
  const SourceLocation where = locationOf(axis->source(), origin);
  const toml::node& key_node = requiredEntry(*axis, "key", where, "[[axis]]");
  if (!key_node.is_string())
    throw StudyError(locationOf(key_node.source(), origin), "axis key = " + describeNode(key_node) + " is not a string");
  StudyAxis result;
  result.where = locationOf(key_node.source(), origin);
  result.key = &sceneKeyAt(key_node.as_string()->get(), result.where, "axis");
  if (const toml::node* values = axis->get("values")) {
    if (axis->get("start") || axis->get("stop") || axis->get("step"))
      throw StudyError(where, "axis over " + result.key->key + " has both 'values' and a start/stop/step range; use one");
    result.values = listValues(*result.key, *values, origin);
  } else {
    result.values = rangeValues(*result.key, *axis, origin);
  }
  result.base = markedValue(*axis, "base", result, origin);
  result.reference = markedValue(*axis, "reference", result, origin);
  return result;
}

std::vector<StudyAxis> parseAxes(const toml::node& node, const std::string& origin) {
  std::vector<StudyAxis> axes;
  if (const toml::array* array = node.as_array()) {
    for (const toml::node& element : *array) axes.push_back(parseAxis(element, origin));
  } else {
    axes.push_back(parseAxis(node, origin));  // a single [axis] table
  }
  return axes;
}

// [overrides] holds dotted scene keys, either quoted ("cut.cut_length_mm" = 0.06) or as TOML's
// nested tables (cut.cut_length_mm = 0.06, [overrides.cut]); both flatten to the dotted name.
void collectOverrides(const toml::table& table, const std::string& prefix, const std::string& origin,
                      std::vector<StudyOverride>& out) {
  for (auto&& [name, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const toml::table* sub = node.as_table(); sub && !findSceneKey(dotted)) {
      collectOverrides(*sub, dotted, origin, out);
      continue;
    }
    const KeyDescriptor& key = sceneKeyAt(dotted, locationOf(name.source(), origin), "override");
    out.push_back(StudyOverride{&key, checkedNode(key, node, origin)});
  }
}

Combine parseCombine(const toml::node& node, const std::string& origin) {
  const SourceLocation where = locationOf(node.source(), origin);
  if (auto* text = node.as_string()) {
    if (text->get() == "grid") return Combine::kGrid;
    if (text->get() == "zip") return Combine::kZip;
    if (text->get() == "one-at-a-time") return Combine::kOneAtATime;
  }
  throw StudyError(where, "combine = " + describeNode(node) +
                              " is not valid; expected \"grid\", \"zip\" or \"one-at-a-time\"");
}

std::string stringEntry(const toml::node& node, const std::string& key, const std::string& origin) {
  if (auto* text = node.as_string()) return text->get();
  throw StudyError(locationOf(node.source(), origin), key + " = " + describeNode(node) + " is not a string");
}

// Axes and overrides must not name the same key twice: which value wins would be a guess.
void checkDistinctKeys(const StudyDefinition& study) {
  std::map<std::string, SourceLocation> seen;
  auto claim = [&](const std::string& key, const SourceLocation& where) {
    auto [it, fresh] = seen.emplace(key, where);
    if (!fresh)
      throw StudyError(where, "'" + key + "' is already set at " + describeLocation(it->second) +
                                  "; an axis or override may name a key only once");
  };
  for (const auto& override_ : study.overrides) claim(override_.key->key, override_.value.where);
  for (const auto& axis : study.axes) claim(axis.key->key, axis.where);
}

void checkZipLengths(const StudyDefinition& study) {
  if (study.combine != Combine::kZip || study.axes.empty()) return;
  const std::size_t n = study.axes.front().values.size();
  for (const auto& axis : study.axes) {
    if (axis.values.size() != n)
      throw StudyError(axis.where, "combine = \"zip\" needs axes of equal length: " + axis.key->key + " has " +
                                       std::to_string(axis.values.size()) + " values, " +
                                       study.axes.front().key->key + " has " + std::to_string(n));
  }
}

// `base` belongs to one-at-a-time (which needs at least one knob); `reference` needs a case that
// differs from another only in that axis, which a zip does not have.
void checkMarks(const StudyDefinition& study) {
  const bool one_at_a_time = study.combine == Combine::kOneAtATime;
  bool any_knob = false;
  for (const StudyAxis& axis : study.axes) {
    any_knob = any_knob || axis.isKnob();
    if (axis.base && !one_at_a_time)
      throw StudyError(axis.base->where, "axis over " + axis.key->key + " has a 'base', which only combine = \"one-at-a-time\" uses");
    if (axis.reference && study.combine == Combine::kZip)
      throw StudyError(axis.reference->where, "axis over " + axis.key->key + " has a 'reference'; combine = \"zip\" has no cases "
                                   "that differ in one axis only (use \"grid\" or \"one-at-a-time\")");
    if (axis.reference && one_at_a_time && !axis.isKnob())
      throw StudyError(axis.reference->where, "axis over " + axis.key->key + " has a 'reference' but no 'base'; with combine = "
                                   "\"one-at-a-time\" only knobs (axes with a base) have references");
  }
  if (one_at_a_time && !any_knob)
    throw StudyError(study.combine_where, "combine = \"one-at-a-time\" needs at least one axis with a 'base' "
                                          "(the value that knob keeps while another varies)");
}

// The values an [[also]] entry gives its axis: a list, or one value.
std::vector<StudyValue> alsoValues(const KeyDescriptor& key, const toml::node& node, const std::string& origin) {
  if (node.is_array()) return listValues(key, node, origin);
  return {checkedNode(key, node, origin)};
}

std::string axisKeyList(const StudyDefinition& study) {
  std::string keys;
  for (const StudyAxis& axis : study.axes) keys += (keys.empty() ? "" : ", ") + axis.key->key;
  return keys.empty() ? "(none)" : keys;
}

std::size_t axisIndexOf(const StudyDefinition& study, const std::string& dotted, const SourceLocation& where) {
  for (std::size_t a = 0; a < study.axes.size(); ++a)
    if (study.axes[a].key->key == dotted) return a;
  throw StudyError(where, "[[also]] names '" + dotted + "', which is not an axis of this study; its axes: " +
                              axisKeyList(study));
}

// An [[also]] table's entries, dotted keys quoted or as TOML sub-tables, like [overrides].
void collectAlso(const toml::table& table, const std::string& prefix, const StudyDefinition& study,
                 std::vector<StudyAlso::AxisValues>& out) {
  for (auto&& [name, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const toml::table* sub = node.as_table(); sub && !findSceneKey(dotted)) {
      collectAlso(*sub, dotted, study, out);
      continue;
    }
    const std::size_t axis = axisIndexOf(study, dotted, locationOf(name.source(), study.origin));
    out.push_back({axis, alsoValues(*study.axes[axis].key, node, study.origin)});
  }
}

StudyAlso parseAlso(const toml::node& node, const StudyDefinition& study) {
  const toml::table* table = node.as_table();
  if (!table) throw StudyError(locationOf(node.source(), study.origin), "each [[also]] must be a table of axis keys");
  StudyAlso also;
  also.where = locationOf(table->source(), study.origin);
  collectAlso(*table, "", study, also.named);
  if (also.named.empty()) throw StudyError(also.where, "[[also]] names no axis; give other values for some of: " + axisKeyList(study));
  std::sort(also.named.begin(), also.named.end(), [](const auto& a, const auto& b) { return a.axis < b.axis; });
  for (std::size_t k = 1; k < also.named.size(); ++k)
    if (also.named[k].axis == also.named[k - 1].axis)
      throw StudyError(also.named[k].values.front().where,
                       "[[also]] names " + study.axes[also.named[k].axis].key->key + " twice; name each axis once");
  return also;
}

// [[also]] refers to the axes, so it is read once they all are, wherever it stands in the file.
std::vector<StudyAlso> parseAlsoTables(const toml::node& node, const StudyDefinition& study) {
  std::vector<StudyAlso> also;
  if (const toml::array* array = node.as_array()) {
    for (const toml::node& element : *array) also.push_back(parseAlso(element, study));
  } else {
    also.push_back(parseAlso(node, study));
  }
  if (study.combine != Combine::kGrid && !also.empty())
    throw StudyError(also.front().where, "[[also]] adds grids of further cases; it needs combine = \"grid\"");
  return also;
}

void applyTopLevel(const std::string& key, const toml::node& node, const std::string& base_dir, StudyDefinition& s) {
  const std::string& origin = s.origin;
  if (key == "name") {
    s.name = stringEntry(node, key, origin);
  } else if (key == "description") {
    stringEntry(node, key, origin);
  } else if (key == "scene") {
    const fs::path path = stringEntry(node, key, origin);
    const fs::path resolved = path.is_absolute() ? path : fs::path(base_dir) / path;
    if (!fs::is_regular_file(resolved))
      throw StudyError(locationOf(node.source(), origin),
                       "scene = " + describeNode(node) + ": no such file '" + resolved.string() + "'");
    s.scene_file = resolved.lexically_normal().string();
  } else if (key == "preset") {
    s.preset = checkedNode(*findSceneKey("preset"), node, origin);
  } else if (key == "combine") {
    s.combine = parseCombine(node, origin);
    s.combine_where = locationOf(node.source(), origin);
  } else if (key == "overrides") {
    const toml::table* table = node.as_table();
    if (!table) throw StudyError(locationOf(node.source(), origin), "overrides must be a table of scene keys");
    collectOverrides(*table, "", origin, s.overrides);
  } else if (key == "axis") {
    s.axes = parseAxes(node, origin);
  }
}

}  // namespace

StudyValue checkedStudyValue(const KeyDescriptor& key, const SceneValue& value, const SourceLocation& where) {
  return checkedValue(key, value, where);
}

bool sameSceneValue(const SceneValue& a, const SceneValue& b) {
  const bool a_text = std::holds_alternative<std::string>(a), b_text = std::holds_alternative<std::string>(b);
  if (a_text || b_text) return a == b;
  auto number = [](const SceneValue& v) {
    if (auto* integer = std::get_if<long long>(&v)) return static_cast<double>(*integer);
    return std::get<double>(v);
  };
  return number(a) == number(b);
}

std::vector<double> expandRange(double start, double stop, double step, const SourceLocation& where) {
  if (!std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step))
    throw StudyError(where, "axis range start/stop/step must be finite numbers");
  if (step == 0) throw StudyError(where, "axis range step = 0; expected a non-zero step");
  const double count = (stop - start) / step;
  if (count < -1e-9)
    throw StudyError(where, "empty range: start = " + formatShortest(start) + ", stop = " + formatShortest(stop) +
                                ", step = " + formatShortest(step) + " (the step must go from start towards stop)");
  if (count > 10000) throw StudyError(where, "axis range has more than 10000 values");
  const long n = static_cast<long>(std::floor(count + 1e-9)) + 1;
  std::vector<double> values;
  for (long i = 0; i < n; ++i) {
    char text[64];
    std::snprintf(text, sizeof text, "%.12g", start + static_cast<double>(i) * step);  // 0.1*3 -> 0.3
    values.push_back(std::stod(text));
  }
  return values;
}

StudyDefinition parseStudy(std::string_view text, const std::string& origin, const std::string& base_dir) {
  toml::table table;
  try {
    table = toml::parse(text, origin);
  } catch (const toml::parse_error& error) {
    throw StudyError(locationOf(error.source(), origin), "TOML syntax error: " + std::string(error.description()));
  }
  StudyDefinition study;
  study.origin = origin;
  study.name = fs::path(origin).stem().string();
  study.combine_where = SourceLocation{origin, 0, 0};
  for (auto&& [name, node] : table) {
    const std::string key(name.str());
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end())
      throwUnknown("study key", key, node, kTopLevelKeys, locationOf(name.source(), origin));
    applyTopLevel(key, node, base_dir, study);
  }
  if (const toml::node* also = table.get("also")) study.also = parseAlsoTables(*also, study);
  checkDistinctKeys(study);
  checkZipLengths(study);
  checkMarks(study);
  return study;
}

bool StudyDefinition::hasAccuracyReference() const {
  for (const StudyAxis& axis : axes)
    if (axis.reference) return true;
  return false;
}

StudyDefinition loadStudyFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StudyError(SourceLocation{path, 0, 0}, "cannot read study file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseStudy(text.str(), path, fs::path(path).parent_path().string());
}

}  // namespace chipdem::studies
