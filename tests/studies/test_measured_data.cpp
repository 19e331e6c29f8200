// Measured forces beside a study (--measured FILE.csv): the parser's every error (file, line,
// column, value, what is valid), the matching of points to cases, the difference columns of the
// summary and the measured markers of the force plots.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "studies/measured_comparison.h"
#include "studies/measured_data.h"
#include "studies/study_plots.h"
#include "studies/summary_columns.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

using testing_support::parse;

// Cases theta000_preview, theta045_preview, theta090_preview, theta045_default.
const std::string kStudy =
    "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [0, 45, 90]\n"
    "[[axis]]\nkey = \"preset\"\nvalues = [\"preview\"]\n"
    "[[also]]\n\"specimen.fibre_orientation_deg\" = 45\npreset = \"default\"\n";

struct Fixture {
  StudyDefinition study = parse(kStudy);
  std::vector<StudyCase> cases = expandCases(study);
  MeasuredData read(const std::string& csv) const { return parseMeasuredCsv(csv, "m.csv", study, cases); }
};

std::string errorOf(const std::string& csv) {
  const Fixture f;
  try {
    f.read(csv);
  } catch (const StudyError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for:\n" << csv;
  return "";
}

TEST(MeasuredData, ReadsPointsWithQuotesCommentsAndEmptyForces) {
  const Fixture f;
  const MeasuredData m = f.read(
      "# measured at rake 10 deg\n"
      "specimen.fibre_orientation_deg, F_c_N_per_mm, F_t_N_per_mm, source\n"
      "\n"
      "45.0, 12.5, 6, \"Lab A, 2024\"\n"
      "90, 30,, Lab B\r\n");
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_EQ(m.points[0].line, 4);
  EXPECT_EQ(m.points[0].F_c_N_per_mm, 12.5);
  EXPECT_EQ(m.points[0].source, "Lab A, 2024");
  EXPECT_TRUE(std::isnan(m.points[1].F_t_N_per_mm));
  EXPECT_EQ(m.points[1].source, "Lab B");
  ASSERT_EQ(m.points[0].keys.size(), 2u);
  EXPECT_FALSE(m.points[0].keys[1].has_value());  // no preset column: every preset
}

TEST(MeasuredData, APointMatchesTheCasesEqualInItsKeys) {
  const Fixture f;
  const MeasuredData m = f.read("specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm\n45,12,6\n");
  std::vector<std::string> matched;
  for (const StudyCase& c : f.cases)
    if (measuredPointMatches(m.points[0], c)) matched.push_back(c.id);
  EXPECT_EQ(matched, (std::vector<std::string>{"theta045_preview", "theta045_default"}));
  const MeasuredData by_preset =
      f.read("preset,specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm\ndefault,45,12,6\n");
  EXPECT_FALSE(measuredPointMatches(by_preset.points[0], f.cases[1]));
  EXPECT_TRUE(measuredPointMatches(by_preset.points[0], f.cases[3]));
}

StudySummary summaryOf(const Fixture& f, const std::vector<double>& F_c) {
  StudySummary s;
  s.parameter_keys = parameterKeys(f.study);
  for (std::size_t i = 0; i < f.cases.size(); ++i) {
    SummaryRow row;
    row.case_id = f.cases[i].id;
    row.status = "completed";
    row.parameter_value = {std::get<long long>(f.cases[i].parameters[0].second) * 1.0, std::nan("")};
    row.parameter_text = {describeSceneValue(f.cases[i].parameters[0].second),
                          describeSceneValue(f.cases[i].parameters[1].second)};
    row.mean_F_c_N_per_mm = F_c[i];
    row.mean_F_t_N_per_mm = 1;
    s.rows.push_back(row);
  }
  return s;
}

const SummaryColumn& columnNamed(const std::vector<SummaryColumn>& table, const std::string& name) {
  for (const SummaryColumn& c : table)
    if (c.name == name) return c;
  throw std::runtime_error("no column " + name);
}

TEST(MeasuredData, SummaryGainsSimulatedMinusMeasuredEmptyWhereNoPointMatches) {
  const Fixture f;
  StudySummary s = summaryOf(f, {1, 10, 20, 14});
  s.rows[2].status = "failed";  // a case that did not complete is not compared
  EXPECT_EQ(summaryColumns(s).size(), summaryTable(s).size());
  for (const std::string& name : summaryColumns(s)) EXPECT_EQ(name.find("measured"), std::string::npos);
  attachMeasured(s, f.read("specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm\n45,12,\n90,25,3\n"), f.cases);
  const auto table = summaryTable(s);
  const SummaryColumn& dc = columnNamed(table, "F_c_minus_measured_N_per_mm");
  const SummaryColumn& dt = columnNamed(table, "F_t_minus_measured_N_per_mm");
  EXPECT_EQ(dc.cell(0), "");    // theta 0: no point
  EXPECT_EQ(dc.cell(1), "-2");  // 10 - 12
  EXPECT_EQ(dt.cell(1), "");    // F_t not measured
  EXPECT_EQ(dc.cell(2), "");    // failed
  EXPECT_EQ(dc.cell(3), "2");   // 14 - 12: the 45 deg point holds at both presets
}

TEST(MeasuredData, ForcePlotsDrawThePointsAsMarkersPerSource) {
  const Fixture f;
  StudySummary s = summaryOf(f, {1, 10, 20, 14});
  attachMeasured(s, f.read("specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm,source\n45,12,5,A\n90,25,,B\n"),
                 f.cases);
  const render::LinePlot plot = forceVersusParameter(s, 0, ForceComponent::kBoth);
  std::vector<std::string> names;
  for (const render::PlotSeries& series : plot.series()) names.push_back(series.name);
  ASSERT_EQ(names.size(), 2u * 2u + 3u) << "F_c and F_t per preset curve, then F_c A, F_c B, F_t A";
  const render::PlotSeries& fc_a = plot.series()[4];
  EXPECT_EQ(fc_a.name, "F_c, A");
  EXPECT_EQ(fc_a.style, render::PlotSeries::Style::kPoints);
  EXPECT_EQ(fc_a.marker, render::PlotSeries::Marker::kDiamond);
  EXPECT_EQ(fc_a.x, (std::vector<double>{45}));  // two cases at 45 deg: drawn once
  EXPECT_EQ(fc_a.y, (std::vector<double>{12}));
  EXPECT_EQ(plot.series()[5].name, "F_c, B");
  EXPECT_EQ(plot.series()[6].name, "F_t, A");
  EXPECT_EQ(plot.series()[6].marker, render::PlotSeries::Marker::kSquare);
  const std::string unnamed =
      forceVersusParameter(s, 0, ForceComponent::kCutting).series().back().name;
  EXPECT_EQ(unnamed, "F_c, B");
}

using MeasuredError = testing_support::ErrorCase;

class MeasuredErrors : public ::testing::TestWithParam<MeasuredError> {};

TEST_P(MeasuredErrors, NameFileLineColumnValueAndWhatIsValid) {
  testing_support::expectParts(errorOf(GetParam().text), GetParam().expected);
}

const std::string kHeader = "specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm\n";

INSTANTIATE_TEST_SUITE_P(
    All, MeasuredErrors,
    ::testing::Values(
        MeasuredError{"unknown_column", "specimen.fibre_orientation,F_c_N_per_mm,F_t_N_per_mm\n45,1,1\n",
                      {"m.csv:1:1", "unknown column 'specimen.fibre_orientation'",
                       "did you mean 'specimen.fibre_orientation_deg'", "valid columns: specimen.fibre_orientation_deg, preset"}},
        MeasuredError{"unswept_scene_key", "tool.rake_angle_deg,F_c_N_per_mm,F_t_N_per_mm\n10,1,1\n",
                      {"m.csv:1:1", "'tool.rake_angle_deg'", "a scene key this study does not sweep"}},
        MeasuredError{"missing_F_t", "specimen.fibre_orientation_deg,F_c_N_per_mm\n45,1\n",
                      {"m.csv:1:", "no column 'F_t_N_per_mm'", "then F_c_N_per_mm, F_t_N_per_mm and optionally source"}},
        MeasuredError{"missing_F_c", "F_t_N_per_mm\n1\n", {"m.csv:1:", "no column 'F_c_N_per_mm'"}},
        MeasuredError{"column_twice", "F_c_N_per_mm,F_t_N_per_mm,F_c_N_per_mm\n1,1,1\n",
                      {"m.csv:1:27", "column 'F_c_N_per_mm' is named twice"}},
        MeasuredError{"key_not_a_number", kHeader + "forty,1,1\n",
                      {"m.csv:2:1", "specimen.fibre_orientation_deg = 'forty' is not a number", "the cases have 0, 45, 90"}},
        MeasuredError{"force_not_a_number", kHeader + "45,1,12 N\n",
                      {"m.csv:2:6", "F_t_N_per_mm = '12 N' is not a number", "a force in N/mm"}},
        MeasuredError{"force_not_finite", kHeader + "45,inf,1\n", {"m.csv:2:4", "F_c_N_per_mm = 'inf' is not a number"}},
        MeasuredError{"key_value_no_case_has", kHeader + "0,1,1\n30,1,1\n",
                      {"m.csv:3:1", "specimen.fibre_orientation_deg = '30' is no case's value", "the cases have 0, 45, 90"}},
        MeasuredError{"preset_no_case_has", "preset,F_c_N_per_mm,F_t_N_per_mm\nfine,1,1\n",
                      {"m.csv:2:1", "preset = 'fine' is no case's value", "the cases have \"preview\", \"default\""}},
        MeasuredError{"combination_no_case_has", "specimen.fibre_orientation_deg,preset,F_c_N_per_mm,F_t_N_per_mm\n0,default,1,1\n",
                      {"m.csv:2", "specimen.fibre_orientation_deg = 0, preset = \"default\"", "matches no case"}},
        MeasuredError{"empty_key", kHeader + ",1,1\n", {"m.csv:2:1", "specimen.fibre_orientation_deg is empty"}},
        MeasuredError{"no_force", kHeader + "45,,\n", {"m.csv:2", "neither F_c_N_per_mm nor F_t_N_per_mm"}},
        MeasuredError{"field_count", kHeader + "45,1\n", {"m.csv:2", "the row has 2 fields; the header has 3"}},
        MeasuredError{"unclosed_quote", kHeader + "45,1,\"1\n", {"m.csv:2", "quoted field is not closed"}},
        MeasuredError{"repeated_point", kHeader + "45,1,1\n0,2,2\n45.0,3,3\n",
                      {"m.csv:4", "specimen.fibre_orientation_deg = 45", "repeats line 2"}},
        MeasuredError{"no_header", "# nothing\n\n", {"m.csv", "no header line"}},
        MeasuredError{"no_points", kHeader, {"m.csv", "no measured points"}}),
    testing_support::errorCaseName);

TEST(MeasuredData, AFileThatCannotBeReadIsNamed) {
  const Fixture f;
  try {
    loadMeasuredCsv("/no/such/measured.csv", f.study, f.cases);
    ADD_FAILURE() << "no error";
  } catch (const StudyError& error) {
    EXPECT_NE(std::string(error.what()).find("/no/such/measured.csv: cannot read"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace chipdem::studies
