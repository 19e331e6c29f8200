#pragma once
// DIR/report.md and DIR/report.json of `chipdem validate` (docs/validation.md): each case's
// measures, each criterion's checks with the measured value beside the limit, the verdict, and
// how each measure is taken. Both written atomically.
#include <string>
#include <vector>

#include "studies/validation_criteria.h"
#include "studies/validation_metrics.h"

namespace chipdem::studies {

struct ValidationReport {
  std::string validation_set;                // the set as named in messages
  ValidationRoles roles;
  std::vector<std::string> shared_keys;      // "key = value" of every case (the set's overrides and --set)
  MeasureDefinitions definitions;
  ValidationLimits limits;
  std::vector<CaseMetrics> cases;            // in case order
  std::vector<CriterionResult> criteria;     // in evaluateCriteria's order
  bool compared_with_measured = false;       // --measured given

  bool pass() const { return allPass(criteria); }
};

void writeValidationMarkdown(const ValidationReport& report, const std::string& path);
void writeValidationJson(const ValidationReport& report, const std::string& path);

// The JSON text, as written (format "chipdem-validation", format_version 1).
std::string validationJson(const ValidationReport& report);

}  // namespace chipdem::studies
