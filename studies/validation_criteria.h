#pragma once
// The validation criteria of `chipdem validate` (docs/validation.md) and their limits, kept in one
// place, evaluated on the cases' measures. Every criterion is a list of checks, one per case (or
// pair of cases) it concerns, each with the measured value beside its limit; a criterion holds
// when all its checks pass. A check whose value could not be measured fails, and so does every
// check on a case that did not complete (its value is shown, but a run cut short is no result).
#include <string>
#include <vector>

#include "studies/validation_metrics.h"

namespace chipdem::studies {

// The limits of the criteria: the one table of them.
struct ValidationLimits {
  double contact_share_min = 0.90;               // contact: each orientation at the validation preset
  double relative_standard_error_max = 0.10;     // resolved: SE / |mean| of F_c and of F_t, each case
  double preset_difference_max = 0.15;           // converged: |F_c - F_c,ref| / |F_c,ref|
  double magnitude_fibre_orientation_deg = 90;   // magnitude: the orientation checked
  double magnitude_F_c_min_N_per_mm = 25;        //   An et al. 2025, J. Compos. Sci. 9:342
  double magnitude_F_c_max_N_per_mm = 70;
  double energy_balance_error_max = 0.01;        // stable: also no case stopped on a diagnostic
};

// Which cases play which part: the validation preset's and the reference preset's.
struct ValidationRoles {
  std::string preset, reference_preset;
};

enum class Comparison { kAtLeast, kAtMost, kWithin, kEquals };

struct CriterionCheck {
  std::string case_id;
  std::string reference_case_id;  // converged: the case at the reference preset; else ""
  std::string quantity;           // "contact_share", "F_c_relative_standard_error", ...
  std::string unit;               // "1" for shares and ratios, "N/mm"
  double measured = 0;            // NaN: not measured (the check fails)
  std::string measured_text;      // instead of a number (the status)
  Comparison comparison = Comparison::kAtLeast;
  double limit = 0, limit_high = 0;  // kWithin: [limit, limit_high]
  std::string limit_text;            // kEquals
  bool pass = false;
  std::string note;  // why a value is missing, the case's message
};

struct CriterionResult {
  std::string name;         // contact, resolved, converged, magnitude, stable
  std::string description;  // one line: what is checked against what
  std::vector<CriterionCheck> checks;
  bool pass() const;
};

// The criteria in their fixed order: contact, resolved, converged, magnitude, stable.
std::vector<CriterionResult> evaluateCriteria(const std::vector<CaseMetrics>& cases, const ValidationRoles& roles,
                                              const ValidationLimits& limits = {});

bool allPass(const std::vector<CriterionResult>& criteria);

}  // namespace chipdem::studies
