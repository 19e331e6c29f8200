#pragma once
// The summary as a list of named columns, the single place that orders them and gives their
// units; summary.csv and summary.h5 are both written from it.
#include <cstdint>
#include <string>
#include <vector>

#include "studies/study_summary.h"

namespace chipdem::studies {

struct SummaryColumn {
  enum class Kind { kText, kReal, kInteger };
  std::string name;
  Kind kind = Kind::kReal;
  std::vector<std::string> text;
  std::vector<double> real;
  std::vector<std::int64_t> integer;
  bool nan_as_empty = false;  // a NaN real is written as an empty cell ("no value")
  std::vector<std::uint8_t> empty;  // per row (or none): 1 when the row has no value here (an empty cell)

  // The value of row r as CSV text (reals in shortest round-trip form).
  std::string cell(std::size_t r) const;
};

std::vector<SummaryColumn> summaryTable(const StudySummary& summary);

}  // namespace chipdem::studies
