// The accuracy table and the Pareto front from fixed synthetic summary rows (hand-computed
// expected numbers), their CSV / markdown output, and the Pareto plot (log axes, labelled points).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/accuracy_plot.h"
#include "studies/accuracy_table.h"
#include "engine/probes/steady_state.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;

SummaryRow row(const std::string& id, const std::vector<std::string>& values, double wall_s, double F_c, double F_t,
               double chip_mm2, std::int64_t bonds) {
  SummaryRow r;
  r.case_id = id;
  r.parameter_text = values;
  for (const std::string& v : values) r.parameter_value.push_back(std::stod(v));
  r.status = "completed";
  r.wall_time_s = wall_s;
  r.cpu_time_s = 0.75 * wall_s;
  r.mean_F_c_N_per_mm = F_c;
  r.mean_F_t_N_per_mm = F_t;
  r.chip_area_mm2 = chip_mm2;
  r.subsurface_damage_um = 10;
  r.bonds_broken = bonds;
  r.particles = 1000;
  r.steps = static_cast<std::int64_t>(wall_s * 100);
  return r;
}

// One at a time around (d 7, sf 0.5) at theta 45: d in {14, 7, 3.5} (reference 3.5), sf in
// {0.5, 0.25} (reference 0.25).
StudySummary oneAtATime() {
  StudySummary s;
  s.study_name = "synthetic";
  s.parameter_keys = {"specimen.fibre_orientation_deg", "specimen.disc_diameter_um", "numerics.time_step_safety_factor"};
  // Dyadic values, so that most expected errors are exact in binary.
  s.rows = {row("theta045_base", {"45", "7", "0.5"}, 10, 2.5, 0.5, 0.25, 300),
            row("theta045_sddu14", {"45", "14", "0.5"}, 2, 3.0, 0.75, 0.3125, 150),
            row("theta045_sddu3.5", {"45", "3.5", "0.5"}, 80, 2.0, 1.0, 0.25, 600),
            row("theta045_ntssf0.25", {"45", "7", "0.25"}, 20, 2.4, 0.5, 0.2, 0)};
  return s;
}

std::vector<AccuracyKnob> knobs() { return {{1, "3.5", std::string("7")}, {2, "0.25", std::string("0.5")}}; }

TEST(AccuracyError, RelativeToTheReference) {
  EXPECT_DOUBLE_EQ(relativeErrorPercent(2.5, 2.0), 25.0);
  EXPECT_DOUBLE_EQ(relativeErrorPercent(-1.5, -2.0), 25.0);  // |reference|: the sign says above / below
  EXPECT_EQ(relativeErrorPercent(0, 0), 0.0);
  EXPECT_TRUE(std::isnan(relativeErrorPercent(1, 0)));
}

TEST(AccuracyTable, OneRowPerCaseAndKnobItBelongsTo) {
  const auto rows = accuracyTable(oneAtATime(), knobs());
  // d: base, d14, d3.5 (the sf case is off the d line); sf: base, sf0.25.
  ASSERT_EQ(rows.size(), 5u);
  std::vector<std::string> ids;
  for (const AccuracyRow& r : rows) ids.push_back(r.knob + ":" + r.case_id);
  EXPECT_EQ(ids, (std::vector<std::string>{
                     "specimen.disc_diameter_um:theta045_base", "specimen.disc_diameter_um:theta045_sddu14",
                     "specimen.disc_diameter_um:theta045_sddu3.5", "numerics.time_step_safety_factor:theta045_base",
                     "numerics.time_step_safety_factor:theta045_ntssf0.25"}));
  const AccuracyRow& base_d = rows[0];
  EXPECT_EQ(base_d.group, "theta 45 deg");
  EXPECT_EQ(base_d.group_id, "theta045");
  EXPECT_TRUE(base_d.is_base);
  EXPECT_FALSE(base_d.is_reference);
  EXPECT_EQ(base_d.reference_case_id, "theta045_sddu3.5");
  EXPECT_EQ(base_d.F_c_error_percent, 25.0);   // 2.5 vs 2.0
  EXPECT_EQ(base_d.F_t_error_percent, -50.0);  // 0.5 vs 1.0
  EXPECT_EQ(base_d.force_error_percent, 50.0);
  EXPECT_EQ(base_d.chip_area_error_percent, 0.0);
  EXPECT_EQ(base_d.bonds_broken_error_percent, -50.0);  // 300 vs 600
  EXPECT_DOUBLE_EQ(base_d.particle_steps, 1000.0 * 1000.0);
  const AccuracyRow& coarse = rows[1];
  EXPECT_EQ(coarse.F_c_error_percent, 50.0);   // 3.0 vs 2.0
  EXPECT_EQ(coarse.F_t_error_percent, -25.0);  // 0.75 vs 1.0
  EXPECT_EQ(coarse.force_error_percent, 50.0);
  EXPECT_EQ(coarse.chip_area_error_percent, 25.0);  // 0.3125 vs 0.25
  EXPECT_EQ(coarse.bonds_broken_error_percent, -75.0);
  EXPECT_EQ(coarse.force_noise_percent, 0.0);  // the synthetic means are exact
  EXPECT_TRUE(rows[2].is_reference);
  EXPECT_EQ(rows[2].force_error_percent, 0.0);
  const AccuracyRow& base_sf = rows[3];  // the base against the sf reference (2.4, 0.5)
  EXPECT_DOUBLE_EQ(base_sf.F_c_error_percent, 4.1666666666666670);  // 0.1 / 2.4
  EXPECT_EQ(base_sf.F_t_error_percent, 0.0);
  EXPECT_DOUBLE_EQ(base_sf.force_error_percent, 4.1666666666666670);
  EXPECT_DOUBLE_EQ(base_sf.chip_area_error_percent, 25.0);  // 0.25 vs 0.2
  EXPECT_TRUE(std::isnan(base_sf.bonds_broken_error_percent));  // reference broke none
}

TEST(AccuracyTable, NoiseCombinesBothStandardErrorsRelativeToTheReference) {
  StudySummary s = oneAtATime();
  s.rows[0].sem_F_c_N_per_mm = 0.3;   // base
  s.rows[2].sem_F_c_N_per_mm = 0.4;   // reference (F_c 2.0)
  s.rows[2].sem_F_t_N_per_mm = 0.05;  // (F_t 1.0)
  const auto rows = accuracyTable(s, knobs());
  EXPECT_DOUBLE_EQ(rows[0].force_noise_percent, 25.0);  // 100 sqrt(0.09 + 0.16) / 2 = 25 > 5
  EXPECT_FALSE(rows[0].forceErrorResolved());            // 50 % is not above 2 x 25 %
  EXPECT_TRUE(rows[1].forceErrorResolved());             // d14: 50 % against 100 sqrt(0.16) / 2 = 20 %
}

TEST(AccuracyTable, MissingOrFailedReferenceGivesNoErrors) {
  StudySummary s = oneAtATime();
  s.rows[2].status = "failed";
  const auto rows = accuracyTable(s, knobs());
  EXPECT_EQ(rows[0].status, "no reference");
  EXPECT_TRUE(std::isnan(rows[0].F_c_error_percent));
  EXPECT_TRUE(std::isnan(rows[0].force_error_percent));
  EXPECT_EQ(rows[2].status, "failed");
  s.rows.erase(s.rows.begin() + 2);
  EXPECT_EQ(accuracyTable(s, knobs())[0].reference_case_id, "");
}

TEST(AccuracyTable, GridReferenceComparesCasesEqualInEveryOtherKey) {
  StudySummary s;
  s.parameter_keys = {"specimen.fibre_orientation_deg", "numerics.time_step_safety_factor"};
  s.rows = {row("a", {"0", "0.5"}, 1, 1.25, 1, 1, 1), row("b", {"0", "0.25"}, 2, 1.0, 1, 1, 1),
            row("c", {"90", "0.5"}, 1, 2.0, 1, 1, 1), row("d", {"90", "0.25"}, 2, 2.5, 1, 1, 1)};
  const auto rows = accuracyTable(s, {{1, "0.25", std::nullopt}});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].group_id, "theta000");
  EXPECT_EQ(rows[0].F_c_error_percent, 25.0);  // 1.25 vs 1.0
  EXPECT_EQ(rows[2].group_id, "theta090");
  EXPECT_EQ(rows[2].reference_case_id, "d");
  EXPECT_DOUBLE_EQ(rows[2].F_c_error_percent, -20.0);  // 2.0 vs 2.5
}

TEST(MeanUncertainty, BatchMeansOverTheSteadyWindow) {
  // Window [2, 11]: 10 samples, 5 blocks of 2 with means 1, 2, 3, 4, 5: std sqrt(2.5), / sqrt(5).
  std::vector<double> cut, values;
  for (int k = 0; k < 14; ++k) cut.push_back(k);
  values = {99, 99, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 99, 99};
  EXPECT_DOUBLE_EQ(batchMeansStandardError(cut, values, 2, 11), std::sqrt(2.5 / 5));
  EXPECT_EQ(batchMeansStandardError(cut, std::vector<double>(14, 7.0), 0, 13), 0.0);  // steady: no noise
  EXPECT_TRUE(std::isnan(batchMeansStandardError(cut, values, 2, 10)));  // 9 samples: 1 per block
}

AccuracyRow point(double wall_s, double error, const std::string& group = "g") {
  AccuracyRow r;
  r.group_id = group;
  r.status = "completed";
  r.wall_time_s = wall_s;
  r.cpu_time_s = NAN;  // not recorded: the front is over wall time
  r.force_error_percent = error;
  return r;
}

TEST(AccuracyPareto, KeepsOnlyRowsNoOtherBeatsInBothCostAndError) {
  std::vector<AccuracyRow> rows = {point(10, 25), point(20, 30), point(40, 5), point(5, 50), point(40, 4),
                                   point(1, 1, "other"), point(60, 0), point(80, 3)};
  rows[6].is_reference = true;  // exact by definition: not a trade-off point
  rows.push_back(point(2, NAN));
  // (5, 50) -> (10, 25) -> (40, 4) -> (80, 3); (20, 30) and (40, 5) are dominated.
  ASSERT_EQ(costMeasureOf(rows, "g"), CostMeasure::kWallTime);
  EXPECT_EQ(paretoFront(rows, "g", CostMeasure::kWallTime), (std::vector<std::size_t>{3, 0, 4, 7}));
  EXPECT_EQ(paretoFront(rows, "other", CostMeasure::kWallTime), (std::vector<std::size_t>{5}));
  EXPECT_TRUE(paretoFront(rows, "none", CostMeasure::kWallTime).empty());
}

TEST(AccuracyPareto, CpuTimeWhenEveryPointHasOne) {
  // Wall times inflated unevenly by other programs; CPU times reorder the first two points.
  std::vector<AccuracyRow> rows = {point(10, 20), point(12, 10), point(30, 5)};
  rows[0].cpu_time_s = 6, rows[1].cpu_time_s = 5, rows[2].cpu_time_s = 20;
  ASSERT_EQ(costMeasureOf(rows, "g"), CostMeasure::kCpuTime);
  EXPECT_EQ(paretoFront(rows, "g", CostMeasure::kCpuTime), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(paretoFront(rows, "g", CostMeasure::kWallTime), (std::vector<std::size_t>{0, 1, 2}));
}

std::string readAll(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(AccuracyOutput, CsvAndMarkdownCarryTheNumbers) {
  const fs::path dir = fs::path(CHIPDEM_STUDY_TEST_OUT) / "accuracy_output";
  fs::create_directories(dir);
  const auto rows = accuracyTable(oneAtATime(), knobs());
  writeAccuracyCsv(rows, (dir / "accuracy.csv").string());
  writeAccuracyMarkdown(rows, "synthetic", (dir / "accuracy.md").string());
  const std::string csv = readAll((dir / "accuracy.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "group,knob,value,is_base,is_reference,case_id,reference_case_id,status,wall_time_s,cpu_time_s,particle_steps,"
            "F_c_mean_N_per_mm,F_t_mean_N_per_mm,F_c_error_percent,F_t_error_percent,force_error_percent,"
            "force_noise_percent,force_error_resolved,chip_area_error_percent,subsurface_damage_error_percent,bonds_broken_error_percent");
  EXPECT_NE(csv.find("theta 45 deg,specimen.disc_diameter_um,14,0,0,theta045_sddu14,theta045_sddu3.5,completed,2,1.5,200000,"
                     "3,0.75,50,-25,50,0,1,25,0,-75\n"),
            std::string::npos)
      << csv;
  const std::string md = readAll((dir / "accuracy.md").string());
  EXPECT_NE(md.find("## theta 45 deg"), std::string::npos);
  EXPECT_NE(md.find("| specimen.disc_diameter_um | 7 (base) | 10.0 | 7.5 | 1e+06 | 2.50 | +25.0 | 0.50 | -50.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 3.5 (ref) |"), std::string::npos);
}

TEST(AccuracyOutput, ParetoPlotHasAPointPerNonReferenceRowAndTheFront) {
  const auto rows = accuracyTable(oneAtATime(), knobs());
  const render::LinePlot plot = paretoPlot(rows, "theta045");
  ASSERT_EQ(plot.series().size(), 3u);  // two knobs and the front
  EXPECT_EQ(plot.series()[0].name, "specimen.disc_diameter_um");
  EXPECT_EQ(plot.series()[0].point_labels, (std::vector<std::string>{"7 (base)", "14"}));
  EXPECT_EQ(plot.series()[1].y.size(), 1u);  // the base only: sf0.25 is that knob's reference
  EXPECT_EQ(plot.series()[2].name, "Pareto front");
  // Over CPU time (every row has one): (1.5 s, 50 %) then the base against the sf reference
  // (7.5 s, 4.17 %).
  EXPECT_EQ(plot.series()[0].x, (std::vector<double>{7.5, 1.5}));
  EXPECT_EQ(plot.series()[2].x, (std::vector<double>{1.5, 7.5}));
  const fs::path png = fs::path(CHIPDEM_STUDY_TEST_OUT) / "accuracy_output" / "pareto.png";
  fs::create_directories(png.parent_path());
  plot.writePng(png.string(), 480, 320);
  EXPECT_GT(fs::file_size(png), 1000u);
}

}  // namespace
}  // namespace chipdem::studies
