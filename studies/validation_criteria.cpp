#include "studies/validation_criteria.h"

#include <cmath>

#include "engine/scene/number_format.h"
#include "studies/study_definition.h"

namespace chipdem::studies {

namespace {

CriterionCheck numberCheck(const CaseMetrics& c, std::string quantity, std::string unit, double measured,
                           Comparison comparison, double limit, double limit_high = 0) {
  CriterionCheck check;
  check.case_id = c.case_id;
  check.quantity = std::move(quantity);
  check.unit = std::move(unit);
  check.measured = measured;
  check.comparison = comparison;
  check.limit = limit;
  check.limit_high = limit_high;
  switch (comparison) {  // NaN compares false: an unmeasured value fails
    case Comparison::kAtLeast: check.pass = measured >= limit; break;
    case Comparison::kAtMost: check.pass = measured <= limit; break;
    case Comparison::kWithin: check.pass = measured >= limit && measured <= limit_high; break;
    case Comparison::kEquals: check.pass = false; break;
  }
  if (std::isnan(measured)) check.note = c.message.empty() ? "not measured" : c.message;
  // What a run that stopped early measured is no result: shown, but it does not pass.
  if (!c.case_id.empty() && c.status != "completed") {
    check.pass = false;
    check.note = c.case_id + " did not complete (" + c.status + ")";
  }
  return check;
}

// A check that fails because the cases it needs are not in the set.
CriterionCheck missingCheck(std::string quantity, std::string unit, Comparison comparison, double limit, double limit_high,
                            std::string note) {
  CaseMetrics none;
  CriterionCheck check = numberCheck(none, std::move(quantity), std::move(unit), std::nan(""), comparison, limit, limit_high);
  check.note = std::move(note);
  return check;
}

double relativeError(double standard_error, double mean) { return standard_error / std::fabs(mean); }

CriterionResult contact(const std::vector<CaseMetrics>& cases, const ValidationRoles& roles, const ValidationLimits& l) {
  CriterionResult r{"contact", "contact share (steady samples in which the tool is loaded) of each orientation at the "
                               "validation preset, at least the limit", {}};
  for (const CaseMetrics& c : cases)
    if (c.preset == roles.preset)
      r.checks.push_back(numberCheck(c, "contact_share", "1", c.contact_share, Comparison::kAtLeast, l.contact_share_min));
  if (r.checks.empty())
    r.checks.push_back(missingCheck("contact_share", "1", Comparison::kAtLeast, l.contact_share_min, 0,
                                    "no case at the validation preset " + roles.preset));
  return r;
}

CriterionResult resolved(const std::vector<CaseMetrics>& cases, const ValidationLimits& l) {
  CriterionResult r{"resolved", "standard error of the steady F_c and of the steady F_t over the absolute mean, each "
                                "case, at most the limit", {}};
  for (const CaseMetrics& c : cases) {
    r.checks.push_back(numberCheck(c, "F_c_relative_standard_error", "1",
                                   relativeError(c.F_c_standard_error_N_per_mm, c.F_c_N_per_mm), Comparison::kAtMost,
                                   l.relative_standard_error_max));
    r.checks.push_back(numberCheck(c, "F_t_relative_standard_error", "1",
                                   relativeError(c.F_t_standard_error_N_per_mm, c.F_t_N_per_mm), Comparison::kAtMost,
                                   l.relative_standard_error_max));
  }
  return r;
}

// Same swept values apart from the preset.
bool samePointOtherPreset(const CaseMetrics& a, const CaseMetrics& b) {
  if (a.parameters.size() != b.parameters.size()) return false;
  for (std::size_t k = 0; k < a.parameters.size(); ++k)
    if (a.parameters[k].first != b.parameters[k].first ||
        (a.parameters[k].first != "preset" && !sameSceneValue(a.parameters[k].second, b.parameters[k].second)))
      return false;
  return true;
}

const CaseMetrics* partnerAt(const std::vector<CaseMetrics>& cases, const CaseMetrics& reference, const std::string& preset) {
  for (const CaseMetrics& c : cases)
    if (c.preset == preset && samePointOtherPreset(c, reference)) return &c;
  return nullptr;
}

CriterionResult converged(const std::vector<CaseMetrics>& cases, const ValidationRoles& roles, const ValidationLimits& l) {
  CriterionResult r{"converged", "abs(F_c - F_c,ref) / abs(F_c,ref), F_c,ref of each case at the reference preset and "
                                 "F_c of the same case at the validation preset, at most the limit", {}};
  for (const CaseMetrics& ref : cases) {
    if (ref.preset != roles.reference_preset) continue;
    const CaseMetrics* c = partnerAt(cases, ref, roles.preset);
    if (!c) {
      r.checks.push_back(missingCheck("F_c_preset_difference", "1", Comparison::kAtMost, l.preset_difference_max, 0,
                                      ref.case_id + " has no case at the validation preset " + roles.preset));
      continue;
    }
    const double difference = std::fabs(c->F_c_N_per_mm - ref.F_c_N_per_mm) / std::fabs(ref.F_c_N_per_mm);
    CriterionCheck check = numberCheck(*c, "F_c_preset_difference", "1", difference, Comparison::kAtMost,
                                       l.preset_difference_max);
    check.reference_case_id = ref.case_id;
    if (ref.status != "completed") check.pass = false, check.note = ref.case_id + " did not complete (" + ref.status + ")";
    r.checks.push_back(check);
  }
  if (r.checks.empty())
    r.checks.push_back(missingCheck("F_c_preset_difference", "1", Comparison::kAtMost, l.preset_difference_max, 0,
                                    "no case at the reference preset " + roles.reference_preset));
  return r;
}

CriterionResult magnitude(const std::vector<CaseMetrics>& cases, const ValidationRoles& roles, const ValidationLimits& l) {
  const std::string theta = formatShortest(l.magnitude_fibre_orientation_deg);
  CriterionResult r{"magnitude", "steady F_c at " + theta + " deg at the validation preset within the measured range "
                                 "(An et al. 2025, J. Compos. Sci. 9:342)", {}};
  for (const CaseMetrics& c : cases)
    if (c.preset == roles.preset && c.fibre_orientation_deg == l.magnitude_fibre_orientation_deg)
      r.checks.push_back(numberCheck(c, "F_c", "N/mm", c.F_c_N_per_mm, Comparison::kWithin, l.magnitude_F_c_min_N_per_mm,
                                     l.magnitude_F_c_max_N_per_mm));
  if (r.checks.empty())
    r.checks.push_back(missingCheck("F_c", "N/mm", Comparison::kWithin, l.magnitude_F_c_min_N_per_mm,
                                    l.magnitude_F_c_max_N_per_mm, "no case at " + theta + " deg at the validation preset"));
  return r;
}

CriterionCheck statusCheck(const CaseMetrics& c) {
  CriterionCheck check;
  check.case_id = c.case_id;
  check.quantity = "status";
  check.unit = "";
  check.measured = std::nan("");
  check.measured_text = c.status;
  check.comparison = Comparison::kEquals;
  check.limit_text = "completed";
  check.pass = c.status == "completed";
  if (!check.pass) check.note = c.message;
  return check;
}

CriterionResult stable(const std::vector<CaseMetrics>& cases, const ValidationLimits& l) {
  CriterionResult r{"stable", "every case completed (no stop on a diagnostic) with an energy balance error at most the "
                              "limit", {}};
  for (const CaseMetrics& c : cases) {
    r.checks.push_back(statusCheck(c));
    r.checks.push_back(numberCheck(c, "energy_balance_error", "1", c.energy_balance_error, Comparison::kAtMost,
                                   l.energy_balance_error_max));
  }
  return r;
}

}  // namespace

bool CriterionResult::pass() const {
  for (const CriterionCheck& check : checks)
    if (!check.pass) return false;
  return !checks.empty();
}

std::vector<CriterionResult> evaluateCriteria(const std::vector<CaseMetrics>& cases, const ValidationRoles& roles,
                                              const ValidationLimits& limits) {
  return {contact(cases, roles, limits), resolved(cases, limits), converged(cases, roles, limits),
          magnitude(cases, roles, limits), stable(cases, limits)};
}

bool allPass(const std::vector<CriterionResult>& criteria) {
  for (const CriterionResult& criterion : criteria)
    if (!criterion.pass()) return false;
  return !criteria.empty();
}

}  // namespace chipdem::studies
