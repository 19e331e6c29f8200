// The validation criteria from synthetic case measures: a set that meets every criterion
// passes, and changing one measure of one case (forces, standard error, contact share, status,
// energy balance, a missing case) flips exactly the criterion that uses it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "studies/validation_criteria.h"

namespace chipdem::studies {
namespace {

const ValidationRoles kRoles{"default", "fine"};

CaseMetrics caseAt(double theta, const std::string& preset, double F_c) {
  CaseMetrics c;
  char id[32];
  std::snprintf(id, sizeof id, "theta%03.0f_%s", theta, preset.c_str());
  c.case_id = id;
  c.preset = preset;
  c.fibre_orientation_deg = theta;
  c.parameters = {{"specimen.fibre_orientation_deg", SceneValue{theta}}, {"preset", SceneValue{preset}}};
  c.status = "completed";
  c.F_c_N_per_mm = F_c;
  c.F_c_standard_error_N_per_mm = 0.05 * F_c;
  c.F_t_N_per_mm = 0.5 * F_c;
  c.F_t_standard_error_N_per_mm = 0.05 * 0.5 * F_c;
  c.contact_share = 0.95;
  c.energy_balance_error = 0.002;
  return c;
}

// Meets every criterion: contact 95 %, SE 5 %, presets within 10 %, 40 N/mm at 90 deg.
std::vector<CaseMetrics> passingSet() {
  return {caseAt(0, "default", 20), caseAt(45, "default", 30), caseAt(90, "default", 40), caseAt(135, "default", 35),
          caseAt(45, "fine", 33),   caseAt(90, "fine", 37)};
}

std::map<std::string, bool> verdicts(const std::vector<CaseMetrics>& cases) {
  std::map<std::string, bool> out;
  for (const CriterionResult& r : evaluateCriteria(cases, kRoles)) out[r.name] = r.pass();
  return out;
}

// The criteria that fail.
std::vector<std::string> failing(const std::vector<CaseMetrics>& cases) {
  std::vector<std::string> names;
  for (const auto& [name, pass] : verdicts(cases))
    if (!pass) names.push_back(name);
  return names;
}

using Names = std::vector<std::string>;

TEST(ValidationCriteria, APassingSetPassesWithOneCheckPerCaseOrPair) {
  const auto criteria = evaluateCriteria(passingSet(), kRoles);
  ASSERT_EQ(criteria.size(), 5u);
  EXPECT_TRUE(allPass(criteria));
  EXPECT_EQ(criteria[0].name, "contact");
  EXPECT_EQ(criteria[0].checks.size(), 4u);   // each orientation at the validation preset
  EXPECT_EQ(criteria[1].checks.size(), 12u);  // F_c and F_t, each case
  EXPECT_EQ(criteria[2].checks.size(), 2u);   // 45 and 90 deg against the reference preset
  EXPECT_EQ(criteria[2].checks[0].case_id, "theta045_default");
  EXPECT_EQ(criteria[2].checks[0].reference_case_id, "theta045_fine");
  EXPECT_NEAR(criteria[2].checks[0].measured, 3.0 / 33.0, 1e-15);
  EXPECT_EQ(criteria[3].checks.size(), 1u);
  EXPECT_EQ(criteria[3].checks[0].case_id, "theta090_default");
  EXPECT_EQ(criteria[3].checks[0].measured, 40);
  EXPECT_EQ(criteria[4].checks.size(), 12u);  // status and energy balance, each case
}

TEST(ValidationCriteria, ContactShareBelowTheLimitFailsContact) {
  auto cases = passingSet();
  cases[3].contact_share = 0.89;
  EXPECT_EQ(failing(cases), Names{"contact"});
  cases[3].contact_share = 0.90;  // the limit itself holds
  EXPECT_TRUE(failing(cases).empty());
  cases[4].contact_share = 0.1;  // the reference preset's cases are not checked
  EXPECT_TRUE(failing(cases).empty());
}

TEST(ValidationCriteria, AStandardErrorAboveTenPercentFailsResolved) {
  auto cases = passingSet();
  cases[5].F_t_standard_error_N_per_mm = 0.11 * cases[5].F_t_N_per_mm;
  EXPECT_EQ(failing(cases), Names{"resolved"});
  cases = passingSet();
  cases[0].F_c_standard_error_N_per_mm = std::nan("");  // too few samples for batch means
  EXPECT_EQ(failing(cases), Names{"resolved"});
}

TEST(ValidationCriteria, PresetsMoreThanFifteenPercentApartFailConverged) {
  auto cases = passingSet();
  cases[4].F_c_N_per_mm = 25;  // 30 against 25: 20 %
  EXPECT_EQ(failing(cases), Names{"converged"});
  cases[4].F_c_N_per_mm = 30 / 1.15 + 0.01;  // just within
  EXPECT_TRUE(failing(cases).empty());
  cases.erase(cases.begin() + 1);  // the 45 deg case at the validation preset is missing
  const auto criteria = evaluateCriteria(cases, kRoles);
  EXPECT_FALSE(criteria[2].pass());
  EXPECT_NE(criteria[2].checks[0].note.find("no case at the validation preset default"), std::string::npos);
}

TEST(ValidationCriteria, ForceAt90DegOutsideTheMeasuredRangeFailsMagnitude) {
  auto cases = passingSet();
  cases[2].F_c_N_per_mm = 24.9, cases[5].F_c_N_per_mm = 24;  // keep converged
  EXPECT_EQ(failing(cases), Names{"magnitude"});
  cases[2].F_c_N_per_mm = 70.1, cases[5].F_c_N_per_mm = 70;
  EXPECT_EQ(failing(cases), Names{"magnitude"});
  cases[2].F_c_N_per_mm = 70, cases[5].F_c_N_per_mm = 70;
  EXPECT_TRUE(failing(cases).empty());
}

TEST(ValidationCriteria, AStoppedCaseOrAnEnergyErrorFailsStable) {
  auto cases = passingSet();
  cases[1].energy_balance_error = 0.011;
  EXPECT_EQ(failing(cases), Names{"stable"});
  cases = passingSet();
  cases[0].status = "failed";
  cases[0].message = "simulation stopped at step 12";
  const auto criteria = evaluateCriteria(cases, kRoles);
  EXPECT_FALSE(criteria[4].pass());
  EXPECT_EQ(criteria[4].checks[0].measured_text, "failed");
  EXPECT_EQ(criteria[4].checks[0].note, "simulation stopped at step 12");
  // Its other measures are shown, but a run cut short passes nothing.
  EXPECT_FALSE(criteria[0].pass());
  EXPECT_EQ(criteria[0].checks[0].measured, 0.95);
  EXPECT_EQ(failing(cases), (Names{"contact", "resolved", "stable"}));
}

TEST(ValidationCriteria, AFailedReferenceCaseFailsConverged) {
  auto cases = passingSet();
  cases[5].status = "failed";
  const auto criteria = evaluateCriteria(cases, kRoles);
  EXPECT_FALSE(criteria[2].checks[1].pass);
  EXPECT_TRUE(criteria[2].checks[0].pass);
}

TEST(ValidationCriteria, WithoutReferenceCasesConvergedFails) {
  auto cases = passingSet();
  cases.resize(4);
  EXPECT_EQ(failing(cases), Names{"converged"});
}

TEST(ValidationCriteria, LimitsComeFromTheTable) {
  ValidationLimits limits;
  limits.contact_share_min = 0.96;
  const auto criteria = evaluateCriteria(passingSet(), kRoles, limits);
  EXPECT_FALSE(criteria[0].pass());
  EXPECT_EQ(criteria[0].checks[0].limit, 0.96);
  EXPECT_EQ(criteria[3].checks[0].limit, 25);
  EXPECT_EQ(criteria[3].checks[0].limit_high, 70);
}

}  // namespace
}  // namespace chipdem::studies
