#include "studies/measured_comparison.h"

namespace chipdem::studies {

void attachMeasured(StudySummary& summary, const MeasuredData& measured, const std::vector<StudyCase>& cases) {
  summary.compared_with_measured = true;
  for (std::size_t r = 0; r < summary.rows.size() && r < cases.size(); ++r) {
    SummaryRow& row = summary.rows[r];
    for (const MeasuredPoint& point : measured.points) {
      if (!measuredPointMatches(point, cases[r])) continue;
      row.has_measured = true;
      row.measured_F_c_N_per_mm = point.F_c_N_per_mm;
      row.measured_F_t_N_per_mm = point.F_t_N_per_mm;
      row.measured_source = point.source;
      break;
    }
  }
}

}  // namespace chipdem::studies
