// report.json of `chipdem validate`: every key carries its unit (or is a share, "1").
#include <sstream>

#include "studies/atomic_text_file.h"
#include "studies/json_text.h"
#include "studies/validation_report.h"

namespace chipdem::studies {

namespace {

const char* comparisonName(Comparison c) {
  switch (c) {
    case Comparison::kAtLeast: return "at_least";
    case Comparison::kAtMost: return "at_most";
    case Comparison::kWithin: return "within";
    case Comparison::kEquals: return "equals";
  }
  return "";
}

std::string jsonValue(const SceneValue& value) {
  if (auto* text = std::get_if<std::string>(&value)) return jsonString(*text);
  if (auto* integer = std::get_if<long long>(&value)) return std::to_string(*integer);
  return jsonNumber(std::get<double>(value));
}

std::string jsonBool(bool value) { return value ? "true" : "false"; }

// "key": value pairs of one object, in order.
class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& json) {
    text_ += (text_.empty() ? "" : ", ") + jsonString(key) + ": " + json;
    return *this;
  }
  JsonObject& number(const std::string& key, double value) { return add(key, jsonNumber(value)); }
  JsonObject& text(const std::string& key, const std::string& value) { return add(key, jsonString(value)); }
  std::string str() const { return "{" + text_ + "}"; }

 private:
  std::string text_;
};

std::string jsonArray(const std::vector<std::string>& items, const std::string& indent) {
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? "," : "") + std::string("\n") + indent + "  " + items[i];
  return text + (items.empty() ? "]" : "\n" + indent + "]");
}

std::string parametersJson(const CaseMetrics& c) {
  JsonObject o;
  for (const auto& [key, value] : c.parameters) o.add(key, jsonValue(value));
  return o.str();
}

void addMeasured(const CaseMetrics& c, JsonObject& o) {
  o.number("measured_F_c_N_per_mm", c.has_measured ? c.measured_F_c_N_per_mm : std::nan(""));
  o.number("measured_F_t_N_per_mm", c.has_measured ? c.measured_F_t_N_per_mm : std::nan(""));
  o.add("measured_source", c.has_measured ? jsonString(c.measured_source) : "null");
  const bool completed = c.status == "completed" && c.has_measured;
  o.number("F_c_minus_measured_N_per_mm", completed ? c.F_c_N_per_mm - c.measured_F_c_N_per_mm : std::nan(""));
  o.number("F_t_minus_measured_N_per_mm", completed ? c.F_t_N_per_mm - c.measured_F_t_N_per_mm : std::nan(""));
}

std::string caseJson(const CaseMetrics& c, bool measured) {
  JsonObject o;
  o.text("case_id", c.case_id).add("parameters", parametersJson(c)).text("preset", c.preset);
  o.number("fibre_orientation_deg", c.fibre_orientation_deg).text("status", c.status).text("message", c.message);
  o.number("F_c_N_per_mm", c.F_c_N_per_mm).number("F_c_standard_error_N_per_mm", c.F_c_standard_error_N_per_mm);
  o.number("F_t_N_per_mm", c.F_t_N_per_mm).number("F_t_standard_error_N_per_mm", c.F_t_standard_error_N_per_mm);
  o.number("contact_share", c.contact_share).add("chip_segments", std::to_string(c.chip_segments));
  o.number("mean_segment_length_mm", c.mean_segment_length_mm);
  o.number("subsurface_damage_depth_mm", c.subsurface_damage_depth_mm);
  o.number("energy_share_fracture", c.energy.fracture).number("energy_share_friction", c.energy.friction);
  o.number("energy_share_damping", c.energy.damping).number("energy_share_outflow", c.energy.outflow);
  o.number("energy_share_stored", c.energy.stored).number("energy_balance_error", c.energy_balance_error);
  if (measured) addMeasured(c, o);
  return o.str();
}

std::string limitJson(const CriterionCheck& check) {
  if (check.comparison == Comparison::kEquals) return jsonString(check.limit_text);
  if (check.comparison == Comparison::kWithin) return "[" + jsonNumber(check.limit) + ", " + jsonNumber(check.limit_high) + "]";
  return jsonNumber(check.limit);
}

std::string checkJson(const CriterionCheck& check) {
  JsonObject o;
  o.text("case_id", check.case_id);
  if (!check.reference_case_id.empty()) o.text("reference_case_id", check.reference_case_id);
  o.text("quantity", check.quantity).text("unit", check.unit);
  o.add("measured", check.measured_text.empty() ? jsonNumber(check.measured) : jsonString(check.measured_text));
  o.text("comparison", comparisonName(check.comparison)).add("limit", limitJson(check));
  o.add("pass", jsonBool(check.pass)).text("note", check.note);
  return o.str();
}

std::string criterionJson(const CriterionResult& criterion) {
  std::vector<std::string> checks;
  for (const CriterionCheck& check : criterion.checks) checks.push_back(checkJson(check));
  return "{\"name\": " + jsonString(criterion.name) + ", \"description\": " + jsonString(criterion.description) +
         ", \"pass\": " + jsonBool(criterion.pass()) + ",\n      \"checks\": " + jsonArray(checks, "      ") + "}";
}

std::string definitionsJson(const MeasureDefinitions& d) {
  return JsonObject()
      .number("contact_threshold_share", d.contact_threshold_share)
      .number("segment_drop_share", d.segment_drop_share)
      .number("damage_depth_quantile", d.damage_depth_quantile)
      .str();
}

std::string limitsJson(const ValidationLimits& l) {
  return JsonObject()
      .number("contact_share_min", l.contact_share_min)
      .number("relative_standard_error_max", l.relative_standard_error_max)
      .number("preset_difference_max", l.preset_difference_max)
      .number("magnitude_fibre_orientation_deg", l.magnitude_fibre_orientation_deg)
      .number("magnitude_F_c_min_N_per_mm", l.magnitude_F_c_min_N_per_mm)
      .number("magnitude_F_c_max_N_per_mm", l.magnitude_F_c_max_N_per_mm)
      .number("energy_balance_error_max", l.energy_balance_error_max)
      .str();
}

std::vector<std::string> quoted(const std::vector<std::string>& texts) {
  std::vector<std::string> items;
  for (const std::string& text : texts) items.push_back(jsonString(text));
  return items;
}

}  // namespace

std::string validationJson(const ValidationReport& r) {
  std::vector<std::string> cases, criteria;
  for (const CaseMetrics& c : r.cases) cases.push_back(caseJson(c, r.compared_with_measured));
  for (const CriterionResult& criterion : r.criteria) criteria.push_back(criterionJson(criterion));
  std::ostringstream js;
  js << "{\n  \"format\": \"chipdem-validation\",\n  \"format_version\": 1,\n"
     << "  \"validation_set\": " << jsonString(r.validation_set) << ",\n"
     << "  \"preset\": " << jsonString(r.roles.preset) << ",\n"
     << "  \"reference_preset\": " << jsonString(r.roles.reference_preset) << ",\n"
     << "  \"pass\": " << jsonBool(r.pass()) << ",\n"
     << "  \"shared_keys\": " << jsonArray(quoted(r.shared_keys), "  ") << ",\n"
     << "  \"definitions\": " << definitionsJson(r.definitions) << ",\n"
     << "  \"limits\": " << limitsJson(r.limits) << ",\n"
     << "  \"cases\": " << jsonArray(cases, "  ") << ",\n"
     << "  \"criteria\": " << jsonArray(criteria, "  ") << "\n}\n";
  return js.str();
}

void writeValidationJson(const ValidationReport& report, const std::string& path) {
  writeTextFileAtomically(path, validationJson(report));
}

}  // namespace chipdem::studies
