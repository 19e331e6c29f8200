#include "studies/measured_data.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "engine/scene/key_suggestion.h"
#include "engine/scene/number_format.h"
#include "studies/csv_fields.h"

namespace chipdem::studies {

namespace {

enum class Role { kKey, kFc, kFt, kSource };

struct Column {
  Role role = Role::kKey;
  std::size_t axis = 0;  // kKey: into the study's axes
  std::string name;
};

struct Context {
  const std::string& origin;
  const StudyDefinition& study;
  const std::vector<StudyCase>& cases;

  SourceLocation at(int line, int column = 0) const { return SourceLocation{origin, line, column}; }
};

std::string listOf(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::vector<std::string> validColumns(const StudyDefinition& study) {
  std::vector<std::string> names;
  for (const StudyAxis& axis : study.axes) names.push_back(axis.key->key);
  names.insert(names.end(), {kMeasuredFcColumn, kMeasuredFtColumn, kMeasuredSourceColumn});
  return names;
}

std::string columnsHint(const StudyDefinition& study) {
  std::vector<std::string> keys;
  for (const StudyAxis& axis : study.axes) keys.push_back(axis.key->key);
  return "the columns of a measured file are any of the study's swept keys (" + (keys.empty() ? "none" : listOf(keys)) +
         "), then " + kMeasuredFcColumn + ", " + kMeasuredFtColumn + " and optionally " + kMeasuredSourceColumn;
}

[[noreturn]] void throwUnknownColumn(const CsvField& field, const Context& c, int line) {
  std::string message = "unknown column '" + field.text + "'";
  if (findSceneKey(field.text)) message += " (a scene key this study does not sweep)";
  if (auto suggestion = closestName(field.text, validColumns(c.study))) message += "; did you mean '" + *suggestion + "'?";
  throw StudyError(c.at(line, field.column), message + "; valid columns: " + listOf(validColumns(c.study)));
}

Column columnFor(const CsvField& field, const Context& c, int line) {
  if (field.text == kMeasuredFcColumn) return Column{Role::kFc, 0, field.text};
  if (field.text == kMeasuredFtColumn) return Column{Role::kFt, 0, field.text};
  if (field.text == kMeasuredSourceColumn) return Column{Role::kSource, 0, field.text};
  for (std::size_t a = 0; a < c.study.axes.size(); ++a)
    if (c.study.axes[a].key->key == field.text) return Column{Role::kKey, a, field.text};
  throwUnknownColumn(field, c, line);
}

bool hasRole(const std::vector<Column>& columns, Role role) {
  for (const Column& column : columns)
    if (column.role == role) return true;
  return false;
}

std::vector<Column> parseHeader(const std::vector<CsvField>& fields, const Context& c, int line) {
  std::vector<Column> columns;
  for (const CsvField& field : fields) {
    for (const Column& seen : columns)
      if (seen.name == field.text)
        throw StudyError(c.at(line, field.column), "column '" + field.text + "' is named twice; name each column once");
    columns.push_back(columnFor(field, c, line));
  }
  for (const auto& [role, name] : {std::make_pair(Role::kFc, kMeasuredFcColumn), std::make_pair(Role::kFt, kMeasuredFtColumn)})
    if (!hasRole(columns, role))
      throw StudyError(c.at(line), std::string("no column '") + name + "'; " + columnsHint(c.study));
  return columns;
}

// The distinct values the cases have for an axis, in case order: "0, 45, 90".
std::string caseValuesOf(const Context& c, std::size_t axis) {
  std::vector<std::string> values;
  for (const StudyCase& sc : c.cases) {
    const std::string text = describeSceneValue(sc.parameters[axis].second);
    if (std::find(values.begin(), values.end(), text) == values.end()) values.push_back(text);
  }
  return listOf(values);
}

std::string cellText(const CsvField& field) { return "'" + field.text + "'"; }

SceneValue keyCell(const CsvField& field, const Column& column, const Context& c, int line) {
  const KeyDescriptor& key = *c.study.axes[column.axis].key;
  const std::string valid = "; the cases have " + caseValuesOf(c, column.axis);
  if (field.text.empty()) throw StudyError(c.at(line, field.column), key.key + " is empty" + valid);
  SceneValue value{field.text};
  if (key.type == KeyType::Double || key.type == KeyType::Integer) {
    const std::optional<double> number = parseWholeDouble(field.text);
    if (!number || !std::isfinite(*number))
      throw StudyError(c.at(line, field.column), key.key + " = " + cellText(field) + " is not a number" + valid);
    value = *number;
  }
  for (const StudyCase& sc : c.cases)
    if (sameSceneValue(sc.parameters[column.axis].second, value)) return value;
  throw StudyError(c.at(line, field.column), key.key + " = " + cellText(field) + " is no case's value" + valid);
}

double forceCell(const CsvField& field, const Column& column, const Context& c, int line) {
  if (field.text.empty()) return std::nan("");  // not measured
  const std::optional<double> number = parseWholeDouble(field.text);
  if (!number || !std::isfinite(*number))
    throw StudyError(c.at(line, field.column), column.name + " = " + cellText(field) +
                                                   " is not a number; expected a force in N/mm, or nothing when not measured");
  return *number;
}

std::string describeKeys(const MeasuredPoint& point, const StudyDefinition& study) {
  std::string text;
  for (std::size_t a = 0; a < point.keys.size(); ++a)
    if (point.keys[a]) text += (text.empty() ? "" : ", ") + study.axes[a].key->key + " = " + describeSceneValue(*point.keys[a]);
  return text.empty() ? "no key columns" : text;
}

void checkMatchesACase(const MeasuredPoint& point, const Context& c) {
  for (const StudyCase& sc : c.cases)
    if (measuredPointMatches(point, sc)) return;
  throw StudyError(c.at(point.line), "the point (" + describeKeys(point, c.study) +
                                         ") matches no case of the study; each value is some case's, but no case has them all");
}

std::string columnNames(const std::vector<Column>& columns) {
  std::vector<std::string> names;
  for (const Column& column : columns) names.push_back(column.name);
  return listOf(names);
}

MeasuredPoint parseRow(const std::vector<CsvField>& fields, const std::vector<Column>& columns, const Context& c, int line) {
  if (fields.size() != columns.size())
    throw StudyError(c.at(line), "the row has " + std::to_string(fields.size()) + " fields; the header has " +
                                     std::to_string(columns.size()) + " (" + columnNames(columns) + ")");
  MeasuredPoint point;
  point.line = line;
  point.keys.resize(c.study.axes.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    switch (columns[k].role) {
      case Role::kKey: point.keys[columns[k].axis] = keyCell(fields[k], columns[k], c, line); break;
      case Role::kFc: point.F_c_N_per_mm = forceCell(fields[k], columns[k], c, line); break;
      case Role::kFt: point.F_t_N_per_mm = forceCell(fields[k], columns[k], c, line); break;
      case Role::kSource: point.source = fields[k].text; break;
    }
  }
  if (std::isnan(point.F_c_N_per_mm) && std::isnan(point.F_t_N_per_mm))
    throw StudyError(c.at(line), std::string("the row has neither ") + kMeasuredFcColumn + " nor " + kMeasuredFtColumn +
                                     "; give at least one");
  checkMatchesACase(point, c);
  return point;
}

bool sameKeys(const MeasuredPoint& a, const MeasuredPoint& b) {
  for (std::size_t k = 0; k < a.keys.size(); ++k)
    if (a.keys[k].has_value() != b.keys[k].has_value() || (a.keys[k] && !sameSceneValue(*a.keys[k], *b.keys[k])))
      return false;
  return true;
}

void checkDistinct(const std::vector<MeasuredPoint>& points, const Context& c) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (sameKeys(points[i], points[j]))
        throw StudyError(c.at(points[i].line), "the point (" + describeKeys(points[i], c.study) + ") repeats line " +
                                                   std::to_string(points[j].line) +
                                                   "; a case is compared with one measured point, so give each once");
}

std::vector<CsvField> fieldsOf(const std::string& line, const Context& c, int number) {
  std::optional<std::vector<CsvField>> fields = splitCsvLine(line);
  if (!fields) throw StudyError(c.at(number), "a quoted field is not closed (a '\"' is missing)");
  return *fields;
}

bool skipped(const std::string& line) {
  const std::string_view text = trimBlanks(line);
  return text.empty() || text.front() == '#';
}

}  // namespace

bool measuredPointMatches(const MeasuredPoint& point, const StudyCase& c) {
  for (std::size_t a = 0; a < point.keys.size() && a < c.parameters.size(); ++a)
    if (point.keys[a] && !sameSceneValue(*point.keys[a], c.parameters[a].second)) return false;
  return true;
}

MeasuredData parseMeasuredCsv(std::string_view text, const std::string& origin, const StudyDefinition& study,
                              const std::vector<StudyCase>& cases) {
  const Context c{origin, study, cases};
  MeasuredData data;
  data.origin = origin;
  std::istringstream lines{std::string(text)};
  std::optional<std::vector<Column>> columns;
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (skipped(line)) continue;
    if (!columns) columns = parseHeader(fieldsOf(line, c, number), c, number);
    else data.points.push_back(parseRow(fieldsOf(line, c, number), *columns, c, number));
  }
  if (!columns) throw StudyError(c.at(0), "no header line; " + columnsHint(study));
  if (data.points.empty()) throw StudyError(c.at(0), "no measured points below the header");
  checkDistinct(data.points, c);
  return data;
}

MeasuredData loadMeasuredCsv(const std::string& path, const StudyDefinition& study, const std::vector<StudyCase>& cases) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StudyError(SourceLocation{path, 0, 0}, "cannot read the measured file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseMeasuredCsv(text.str(), path, study, cases);
}

}  // namespace chipdem::studies
