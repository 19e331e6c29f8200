#pragma once
// Measured forces to set beside a study's (`--measured FILE.csv`, docs/studies.md): a CSV file
// whose columns are some of the study's swept keys, then `F_c_N_per_mm`, `F_t_N_per_mm` and
// optionally `source`. Each row is one measured point; it belongs to the cases whose swept keys
// equal its key cells. Every problem is a StudyError naming the file, the line, the column, the
// value and what would be valid.
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "studies/study_cases.h"
#include "studies/study_definition.h"

namespace chipdem::studies {

inline constexpr const char* kMeasuredFcColumn = "F_c_N_per_mm";
inline constexpr const char* kMeasuredFtColumn = "F_t_N_per_mm";
inline constexpr const char* kMeasuredSourceColumn = "source";

struct MeasuredPoint {
  int line = 0;  // in the file, 1-based
  // Per study axis (StudyDefinition::axes order): the row's value, or nothing when the file has
  // no column for that axis (the point then holds for every value of it).
  std::vector<std::optional<SceneValue>> keys;
  double F_c_N_per_mm = std::nan("");  // NaN: not measured (an empty cell)
  double F_t_N_per_mm = std::nan("");
  std::string source;  // "" when the file has no source
};

struct MeasuredData {
  std::string origin;  // the file as named in messages
  std::vector<MeasuredPoint> points;
};

// Whether `point` belongs to case `c` (every key the point gives equals the case's value).
bool measuredPointMatches(const MeasuredPoint& point, const StudyCase& c);

// Parses and checks the text against the study's axes and cases: the header names known
// columns (each once, both force columns present), every row has as many fields as the header,
// key cells are values some case has and together match a case, force cells are numbers or
// empty (not both), no two rows give the same keys, and there is at least one row. Blank lines
// and lines starting with '#' are skipped. Throws StudyError.
MeasuredData parseMeasuredCsv(std::string_view text, const std::string& origin, const StudyDefinition& study,
                              const std::vector<StudyCase>& cases);
// Reads and parses a file; StudyError also when it cannot be read.
MeasuredData loadMeasuredCsv(const std::string& path, const StudyDefinition& study, const std::vector<StudyCase>& cases);

}  // namespace chipdem::studies
