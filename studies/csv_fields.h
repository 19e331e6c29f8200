#pragma once
// One line of a CSV file split into its fields: separated by commas, a field may be quoted
// ("An et al., 2025"; "" stands for a quote inside), blanks around a field are dropped.
#include <optional>
#include <string>
#include <vector>

namespace chipdem::studies {

struct CsvField {
  std::string text;
  int column = 1;  // 1-based character column where the field starts in the line
};

// The fields of `line` (a trailing '\r' is dropped), or nothing when a quote is not closed.
std::optional<std::vector<CsvField>> splitCsvLine(const std::string& line);

}  // namespace chipdem::studies
