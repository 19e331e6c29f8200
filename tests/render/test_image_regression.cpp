// Image regression: the synthetic mid-cut state in every colour mode, and one plot, against
// tests/baselines/*.png. Regenerate: CHIPDEM_REGENERATE_BASELINES=1 chipdem_render_tests.
#include <gtest/gtest.h>
#include <cmath>
#include <iostream>
#include <vtkImageData.h>

#include "render/color_modes.h"
#include "render/frame_renderer.h"
#include "render/line_plot.h"
#include "render/run_plots.h"
#include "render_test_support.h"

namespace chipdem::render {
namespace {

using testing::compareWithBaseline;
using testing::testScene;

constexpr int kW = 480, kH = 270;

vtkSmartPointer<vtkImageData> renderScene(const std::string& mode, const io::FrameState& frame) {
  RenderOptions o;
  o.width_px = kW;
  o.height_px = kH;
  o.color_mode = mode;
  FrameRenderer r(o);
  r.setBonds(&testScene().bonds);
  return r.render(testScene().run, frame);
}

class ColorModeImage : public ::testing::TestWithParam<std::string> {};

TEST_P(ColorModeImage, MatchesBaseline) {
  auto img = renderScene(GetParam(), testScene().frame);
  ASSERT_EQ(img->GetDimensions()[0], kW);
  ASSERT_EQ(img->GetDimensions()[1], kH);
  auto cmp = compareWithBaseline(img, "frame_" + GetParam());
  EXPECT_TRUE(cmp.same) << cmp.message;
}

INSTANTIATE_TEST_SUITE_P(AllModes, ColorModeImage,
                         ::testing::Values("camera", "material", "damage", "velocity", "stress"),
                         [](const auto& info) { return info.param; });

TEST(ColorModeRegistry, EveryModeIsTestedAndDocumented) {
  ASSERT_EQ(colorModes().size(), 5u);
  for (const auto& m : colorModes()) {
    EXPECT_FALSE(m.description.empty()) << m.name;
    io::FrameState f = testScene().frame;
    auto res = m.colorize({testScene().run, f, &testScene().bonds, std::nullopt, {}});
    EXPECT_EQ(res.rgb.size(), testScene().run.particleCount()) << m.name;
    EXPECT_EQ(res.legend.has_value(), m.has_legend) << m.name;
  }
  EXPECT_EQ(findColorMode("nope"), nullptr);
  EXPECT_EQ(colorModeNames(), "camera, material, damage, velocity, stress");
}

TEST(PlotImage, ForcePlotMatchesBaseline) {
  io::ForceSeries f;
  for (int i = 0; i < 60; ++i) {
    f.time_s.push_back(i * 1e-6);
    f.cut_length_mm.push_back(i * 2e-3);
    const double ramp = std::min(1.0, i / 15.0);
    f.F_c_N_per_mm.push_back(40 * ramp + 4 * std::sin(i * 0.9));
    f.F_t_N_per_mm.push_back(12 * ramp + 2 * std::cos(i * 1.3));
  }
  io::RunSummary sum;
  sum.status = "completed";
  sum.mean_F_c_N_per_mm = 40.1;
  sum.std_F_c_N_per_mm = 2.8;
  sum.mean_F_t_N_per_mm = 12.0;
  sum.std_F_t_N_per_mm = 1.4;
  LinePlot p = forcePlot(f, &sum, 0.048, 0.118);
  auto img = p.render(kW, kH);
  auto cmp = compareWithBaseline(img, "plot_forces");
  EXPECT_TRUE(cmp.same) << cmp.message;
}

TEST(PlotImage, ErrorBarsAndPointsRender) {
  LinePlot p("F_c against fibre angle", "fibre orientation (deg)", "F_c (N/mm)");
  PlotSeries s;
  s.name = "F_c";
  s.x = {0, 45, 90, 135};
  s.y = {30, 42, 55, 48};
  s.y_error = {2, 3, 4, 3};
  s.style = PlotSeries::Style::kLineAndPoints;
  p.add(s);
  auto img = p.render(320, 180);
  EXPECT_EQ(img->GetDimensions()[0], 320);
  PlotSeries bad;
  bad.x = {1, 2};
  bad.y = {1};
  EXPECT_THROW(p.add(bad), std::invalid_argument);
}

// The comparison must be able to fail: one particle moved, one colour changed.
TEST(ImageCompare, DetectsOneMovedParticle) {
  const auto base = renderScene("camera", testScene().frame);
  io::FrameState moved = testScene().frame;
  // A fibre disc in the view, moved by twelve diameters up, out of the workpiece into the air (in
  // the camera mode a disc inside intact material lies behind the continuum its bonds fill).
  const auto& run = testScene().run;
  std::size_t pick = 0;
  for (std::size_t i = 0; i < run.particleCount(); ++i) {
    const auto& p = moved.position_m[i];
    if (run.kind[i] == 0 && std::fabs(p[0] - moved.tool_position_m[0] - 80e-6) < 5e-6 &&
        std::fabs(p[1] - moved.tool_position_m[1] + 30e-6) < 5e-6) {
      pick = i;
      break;
    }
  }
  ASSERT_NE(pick, 0u);
  moved.position_m[pick][1] += 12 * run.geometry.disc_diameter_m;
  const auto changed = renderScene("camera", moved);
  vtkSmartPointer<vtkImageData> diff;
  const double err = testing::imageError(changed, base, &diff);
  if (err <= testing::kImageDiffThreshold) {
    writePng(changed, testing::outputDir() + "/moved_particle.rendered.png");
    writePng(diff, testing::outputDir() + "/moved_particle.diff.png");
  }
  EXPECT_GT(err, testing::kImageDiffThreshold) << "a moved particle went unnoticed";
  std::cout << "thresholded error for one moved particle: " << err << '\n';
  const double same = testing::imageError(renderScene("camera", testScene().frame), base);
  EXPECT_LE(same, testing::kImageDiffThreshold);
}

TEST(ImageCompare, DetectsOneChangedColor) {
  // At twice the size: the comparison forgives a pixel's shift, so a disc of 7 pixels on a
  // striped background of similar colours shows too little.
  RenderOptions big;
  big.width_px = 2 * kW;
  big.height_px = 2 * kH;
  big.color_mode = "material";
  FrameRenderer before(big);
  before.setBonds(&testScene().bonds);
  const auto base = before.render(testScene().run, testScene().frame);
  // Recolour one matrix particle (in view, away from the crack) as a clamped one.
  SyntheticRun s = testScene();
  std::size_t pick = 0;
  for (std::size_t i = 0; i < s.run.particleCount(); ++i) {
    const auto& p = s.frame.position_m[i];
    if (s.run.kind[i] == 1 && !s.run.clamped[i] &&
        std::fabs(p[0] - s.frame.tool_position_m[0] - 120e-6) < 8e-6 &&
        std::fabs(p[1] - s.frame.tool_position_m[1] + 20e-6) < 8e-6) {
      pick = i;
      break;
    }
  }
  ASSERT_NE(pick, 0u) << "no matrix particle found at the probe position";
  s.run.clamped[pick] = 1;
  FrameRenderer r(big);
  r.setBonds(&s.bonds);
  const auto changed = r.render(s.run, s.frame);
  vtkSmartPointer<vtkImageData> diff;
  const double err = testing::imageError(changed, base, &diff);
  if (err <= testing::kImageDiffThreshold) {
    writePng(changed, testing::outputDir() + "/changed_color.rendered.png");
    writePng(diff, testing::outputDir() + "/changed_color.diff.png");
  }
  EXPECT_GT(err, testing::kImageDiffThreshold) << "particle " << pick;
  std::cout << "thresholded error for one recoloured particle: " << err << '\n';
}

}  // namespace
}  // namespace chipdem::render
