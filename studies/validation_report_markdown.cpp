// report.md of `chipdem validate`: the verdict, the criteria table (measured beside limit), the
// cases table, and how each measure is taken.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/scene/number_format.h"
#include "studies/atomic_text_file.h"
#include "studies/validation_report.h"

namespace chipdem::studies {

namespace {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string percent(double share, int decimals = 1) { return std::isfinite(share) ? fixed(100 * share, decimals) + " %" : "n/a"; }

// A check's value in the unit people read it in: shares and ratios as percentages.
std::string shown(double value, const std::string& unit) {
  if (!std::isfinite(value)) return "n/a";
  return unit == "1" ? percent(value) : fixed(value, 2) + (unit.empty() ? "" : " " + unit);
}

std::string limitText(const CriterionCheck& c) {
  switch (c.comparison) {
    case Comparison::kAtLeast: return ">= " + shown(c.limit, c.unit);
    case Comparison::kAtMost: return "<= " + shown(c.limit, c.unit);
    case Comparison::kWithin: return formatShortest(c.limit) + " to " + formatShortest(c.limit_high) + " " + c.unit;
    case Comparison::kEquals: return c.limit_text;
  }
  return "";
}

std::string measuredText(const CriterionCheck& c) {
  return c.measured_text.empty() ? shown(c.measured, c.unit) : c.measured_text;
}

std::string cell(std::string text) {
  for (char& ch : text)
    if (ch == '|' || ch == '\n') ch = ch == '|' ? '/' : ' ';
  return text;
}

std::string repeated(const std::string& text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

void writeCriteria(const ValidationReport& r, std::ostream& md) {
  md << "## Criteria\n\n| criterion | holds | what |\n|---|---|---|\n";
  for (const CriterionResult& c : r.criteria)
    md << "| " << c.name << " | " << (c.pass() ? "yes" : "**no**") << " | " << cell(c.description) << " |\n";
  md << "\n| criterion | case | quantity | measured | limit | pass | note |\n|---|---|---|---:|---|---|---|\n";
  for (const CriterionResult& c : r.criteria)
    for (const CriterionCheck& check : c.checks)
      md << "| " << c.name << " | " << check.case_id << (check.reference_case_id.empty() ? "" : " vs " + check.reference_case_id)
         << " | " << check.quantity << " | " << measuredText(check) << " | " << limitText(check) << " | "
         << (check.pass ? "yes" : "**no**") << " | " << cell(check.note) << " |\n";
}

void writeCases(const ValidationReport& r, std::ostream& md) {
  md << "\n## Cases\n\n| case | preset | theta (deg) | status | F_c (N/mm) | SE F_c | F_t (N/mm) | SE F_t | contact | "
        "chip segments | segment length (mm) | damage depth (mm) | fracture | friction | damping | outflow | stored | "
        "balance error |"
     << (r.compared_with_measured ? " measured F_c (N/mm) | measured F_t (N/mm) | source |" : "") << "\n|---|---|---:|---|"
     << repeated("---:|", 14)
     << (r.compared_with_measured ? "---:|---:|---|" : "") << "\n";
  for (const CaseMetrics& c : r.cases) {
    md << "| " << c.case_id << " | " << c.preset << " | " << formatShortest(c.fibre_orientation_deg) << " | " << c.status
       << " | " << fixed(c.F_c_N_per_mm, 2) << " | " << fixed(c.F_c_standard_error_N_per_mm, 2) << " | "
       << fixed(c.F_t_N_per_mm, 2) << " | " << fixed(c.F_t_standard_error_N_per_mm, 2) << " | " << percent(c.contact_share)
       << " | " << c.chip_segments << " | " << fixed(c.mean_segment_length_mm, 4) << " | "
       << fixed(c.subsurface_damage_depth_mm, 4) << " | " << percent(c.energy.fracture) << " | "
       << percent(c.energy.friction) << " | " << percent(c.energy.damping) << " | " << percent(c.energy.outflow) << " | "
       << percent(c.energy.stored) << " | " << percent(c.energy_balance_error, 2) << " |";
    if (r.compared_with_measured)
      md << " " << (c.has_measured ? fixed(c.measured_F_c_N_per_mm, 2) : "") << " | "
         << (c.has_measured ? fixed(c.measured_F_t_N_per_mm, 2) : "") << " | " << cell(c.measured_source) << " |";
    md << "\n";
  }
}

void writeDefinitions(const ValidationReport& r, std::ostream& md) {
  const MeasureDefinitions& d = r.definitions;
  md << "\n## How each measure is taken\n\n"
     << "- **Steady window**: the force samples from `probes.steady_state_start_fraction` of the cut to its end (as "
        "`/summary`'s means).\n"
     << "- **F_c, F_t**: the steady means (`/summary`); **SE**: their batch-means standard errors (5 contiguous "
        "blocks of the window).\n"
     << "- **Contact**: the share of the window's samples with F_c above " << percent(d.contact_threshold_share, 0)
     << " of the window's mean F_c.\n"
     << "- **Chip segments**: load-drop cycles of F_c in the window: a drop of more than "
     << percent(d.segment_drop_share, 0)
     << " of the mean F_c from the highest F_c since the last drop counts one segment, and F_c must rise as much again "
        "before the next counts; **segment length**: the mean distance along the cut between successive drops' peaks "
        "(n/a below two).\n"
     << "- **Damage depth**: the " << fixed(100 * d.damage_depth_quantile, 0)
     << "th percentile (nearest rank) of the depth below the cut plane of the bonds that broke below it (`/failures` "
        "tool_dy_um; outflow cuts excluded); 0 when none did.\n"
     << "- **Energy shares**: fracture, friction, damping and outflow dissipated, and the energy still stored "
        "(kinetic, bond, contact), over the tool's work, at the end of the cut (`/energy`); **balance error**: "
        "`/summary` energy_balance_error.\n";
}

}  // namespace

void writeValidationMarkdown(const ValidationReport& r, const std::string& path) {
  std::ostringstream md;
  std::size_t holding = 0;
  for (const CriterionResult& c : r.criteria) holding += c.pass();
  md << "# Validation report\n\n"
     << "Validation set: " << r.validation_set << "; validation preset `" << r.roles.preset << "`, reference preset `"
     << r.roles.reference_preset << "`.\n";
  if (!r.shared_keys.empty()) {
    md << "Every case:";
    for (std::size_t k = 0; k < r.shared_keys.size(); ++k) md << (k ? ", " : " ") << "`" << r.shared_keys[k] << "`";
    md << ".\n";
  }
  md << "\n**" << (r.pass() ? "PASS" : "FAIL") << "**: " << holding << " of " << r.criteria.size()
     << " criteria hold.\n\n";
  writeCriteria(r, md);
  writeCases(r, md);
  writeDefinitions(r, md);
  writeTextFileAtomically(path, md.str());
}

}  // namespace chipdem::studies
