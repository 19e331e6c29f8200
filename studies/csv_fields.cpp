#include "studies/csv_fields.h"

#include "engine/scene/number_format.h"

namespace chipdem::studies {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// Reads one field from `at`, leaving `at` on the comma after it (or the line's end).
std::optional<CsvField> readField(const std::string& line, std::size_t& at) {
  while (at < line.size() && isBlank(line[at])) ++at;
  CsvField field;
  field.column = static_cast<int>(at) + 1;
  if (at < line.size() && line[at] == '"') {
    for (++at;; ++at) {
      if (at >= line.size()) return std::nullopt;
      if (line[at] != '"') {
        field.text += line[at];
      } else if (at + 1 < line.size() && line[at + 1] == '"') {
        field.text += '"';
        ++at;
      } else {
        break;
      }
    }
    ++at;
  }
  const std::size_t rest = at;
  while (at < line.size() && line[at] != ',') ++at;
  field.text += std::string(trimBlanks(std::string_view(line).substr(rest, at - rest)));
  return field;
}

}  // namespace

std::optional<std::vector<CsvField>> splitCsvLine(const std::string& text) {
  const std::string line = !text.empty() && text.back() == '\r' ? text.substr(0, text.size() - 1) : text;
  std::vector<CsvField> fields;
  std::size_t at = 0;
  while (true) {
    std::optional<CsvField> field = readField(line, at);
    if (!field) return std::nullopt;
    fields.push_back(*field);
    if (at >= line.size()) return fields;
    ++at;  // the comma
  }
}

}  // namespace chipdem::studies
