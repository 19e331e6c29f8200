#pragma once
// The study's summary rows set beside the measured points: each case gets the point it matches
// (the file's rows are distinct in their keys, so at most one), for the difference columns of
// summary.csv and the measured markers of the force plots.
#include <vector>

#include "studies/measured_data.h"
#include "studies/study_summary.h"

namespace chipdem::studies {

// Sets every row's measured values (rows in case order, as collectSummary gives them) and
// marks the summary as compared.
void attachMeasured(StudySummary& summary, const MeasuredData& measured, const std::vector<StudyCase>& cases);

}  // namespace chipdem::studies
