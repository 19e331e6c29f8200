// The study plots: which parameters get a plot, the curves per combination, and an image-diff
// regression test. Simulation results change as the engine's physics is tuned, so the regression
// image is made from fixed synthetic summary rows, not from a run (the smoke study's own plots are
// checked for existence in test_study_end_to_end.cpp).
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include "render/image_compose.h"
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/frame_renderer.h"
#include "studies/study_plots.h"
#include "studies/summary_columns.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;

// 12 orientations x 2 rake angles at one depth: smooth made-up forces with a spread.
StudySummary syntheticSummary() {
  StudySummary s;
  s.study_name = "synthetic";
  s.parameter_keys = {"specimen.fibre_orientation_deg", "tool.rake_angle_deg", "cut.depth_of_cut_mm"};
  for (double rake : {0.0, 10.0}) {
    for (int k = 0; k < 12; ++k) {
      const double theta = 15.0 * k, t = theta * M_PI / 180;
      SummaryRow row;
      row.case_id = "theta" + std::to_string(k * 15) + "_rake" + std::to_string(int(rake));
      row.parameter_value = {theta, rake, 0.05};
      row.parameter_text = {std::to_string(k * 15), std::to_string(int(rake)), "0.05"};
      row.status = "completed";
      row.mean_F_c_N_per_mm = 0.6 + 0.35 * std::sin(t) - 0.01 * rake;
      row.std_F_c_N_per_mm = 0.05 + 0.03 * std::cos(t) * std::cos(t);
      row.mean_F_t_N_per_mm = 0.25 + 0.2 * std::sin(2 * t) - 0.005 * rake;
      row.std_F_t_N_per_mm = 0.04;
      row.sem_F_c_N_per_mm = 0.4 * row.std_F_c_N_per_mm;
      row.sem_F_t_N_per_mm = 0.4 * row.std_F_t_N_per_mm;
      s.rows.push_back(row);
    }
  }
  return s;
}

TEST(StudyPlot, PlotsOnlyParametersThatVary) {
  const StudySummary s = syntheticSummary();
  EXPECT_EQ(plottableParameters(s), (std::vector<std::size_t>{0, 1}));  // depth has one value
  EXPECT_EQ(plotStem(s.parameter_keys[0]), "force_vs_orientation");
  EXPECT_EQ(plotStem(s.parameter_keys[1]), "force_vs_rake");
}

TEST(StudyPlot, OneCurvePerComponentAndCombination) {
  StudySummary s = syntheticSummary();
  s.rows[3].status = "failed";  // failed cases are left out
  const render::LinePlot plot = forceVersusParameter(s, 0, ForceComponent::kBoth);
  ASSERT_EQ(plot.series().size(), 4u);
  EXPECT_EQ(plot.series()[0].name, "F_c, rake 0 deg");
  EXPECT_EQ(plot.series()[1].name, "F_t, rake 0 deg");
  EXPECT_EQ(plot.series()[0].x.size(), 11u);
  EXPECT_EQ(plot.series()[2].x.size(), 12u);
  EXPECT_EQ(plot.series()[0].y_error.size(), plot.series()[0].y.size());
  EXPECT_EQ(forceVersusParameter(s, 1, ForceComponent::kCutting).series().size(), 12u);  // one per theta
}

TEST(StudyPlot, ForceVersusOrientationMatchesBaseline) {
  const auto image = forceVersusParameter(syntheticSummary(), 0, ForceComponent::kBoth).render(480, 270);
  const fs::path baseline = fs::path(CHIPDEM_BASELINE_DIR) / "study_force_vs_orientation.png";
  const char* regenerate = std::getenv("CHIPDEM_REGENERATE_BASELINES");
  if (regenerate && std::string(regenerate) == "1") {
    render::writePng(image, baseline.string());
    GTEST_SKIP() << "regenerated " << baseline;
  }
  ASSERT_TRUE(fs::exists(baseline)) << baseline << " is missing (CHIPDEM_REGENERATE_BASELINES=1 creates it)";
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(baseline.string().c_str());
  reader->Update();
  const double error = render::imageDifference(image, reader->GetOutput());
  if (error > 0.5) {
    fs::create_directories(CHIPDEM_STUDY_TEST_OUT);
    const std::string rendered = std::string(CHIPDEM_STUDY_TEST_OUT) + "/study_force_vs_orientation.rendered.png";
    render::writePng(image, rendered);
    FAIL() << "plot differs from " << baseline << " (error " << error << "); rendered: " << rendered;
  }
}

// The comparison is sharp enough to see one point moved by a tenth of the force scale.
TEST(StudyPlot, ImageDiffDetectsOneChangedPoint) {
  StudySummary changed = syntheticSummary();
  changed.rows[5].mean_F_c_N_per_mm += 0.1;
  const auto a = forceVersusParameter(syntheticSummary(), 0, ForceComponent::kBoth).render(480, 270);
  const auto b = forceVersusParameter(changed, 0, ForceComponent::kBoth).render(480, 270);
  EXPECT_EQ(render::imageDifference(a, a), 0);
  EXPECT_GT(render::imageDifference(a, b), 0.5);
}

TEST(StudyPlot, WritesPngAndCsvPerVaryingParameter) {
  const fs::path dir = fs::path(CHIPDEM_STUDY_TEST_OUT) / "plots_synthetic";
  fs::remove_all(dir);
  const auto files = writeStudyPlots(syntheticSummary(), dir.string(), 320, 180);
  for (const char* name : {"force_vs_orientation.png", "force_vs_orientation.csv", "force_vs_orientation_ratio.csv", "force_vs_rake.png",
                           "force_vs_rake.csv", "force_vs_rake_F_c.png", "force_vs_rake_F_t.png"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_FALSE(fs::exists(dir / "force_vs_depth.png"));
}

TEST(StudyPlot, ComponentsOffsetWithDistinctMarkersStandardErrorsAndARatioPanel) {
  const StudySummary s = syntheticSummary();
  const render::LinePlot plot = forceVersusParameter(s, 0, ForceComponent::kBoth);
  const render::PlotSeries& fc = plot.series()[0];
  const render::PlotSeries& ft = plot.series()[1];
  EXPECT_NE(fc.marker, ft.marker);
  EXPECT_LT(fc.x_offset, 0);
  EXPECT_GT(ft.x_offset, 0);
  EXPECT_DOUBLE_EQ(fc.y_error[1], s.rows[1].sem_F_c_N_per_mm);  // standard errors, not std
  const render::LinePlot ratio = ratioVersusParameter(s, 0);
  ASSERT_EQ(ratio.series().size(), 2u);  // one per rake angle
  const SummaryRow& r = s.rows[3];
  const double want = r.mean_F_t_N_per_mm / r.mean_F_c_N_per_mm;
  EXPECT_DOUBLE_EQ(ratio.series()[0].y[3], want);
  EXPECT_NEAR(ratio.series()[0].y_error[3],
              want * std::hypot(r.sem_F_c_N_per_mm / r.mean_F_c_N_per_mm, r.sem_F_t_N_per_mm / r.mean_F_t_N_per_mm), 1e-12);
}

TEST(StudySummaryCsv, MissingResultsAreEmptyCellsNotZeros) {
  StudySummary s = syntheticSummary();
  s.rows[1].status = "missing";
  s.rows[1].has_results = false;
  s.rows[1].mean_F_c_N_per_mm = 0;
  s.rows[1].cpu_time_s = std::nan("");
  const auto table = summaryTable(s);
  for (const SummaryColumn& column : table) {
    if (column.name == "case_id" || column.name == "status" || column.name == "message" ||
        column.name.find('.') != std::string::npos)
      continue;
    EXPECT_EQ(column.cell(1), "") << column.name << " of a missing case";
  }
  for (const SummaryColumn& column : table) {
    if (column.name == "F_c_mean_N_per_mm") EXPECT_NE(column.cell(0), "");
  }
}

}  // namespace
}  // namespace chipdem::studies
