// Keys and ranges: every mode's colours stay visible on its background, colour-bar titles fit
// at every supported size, the material key names its colours, ranges are robust or fixed.
#include <gtest/gtest.h>

#include <cmath>

#include "render/color_modes.h"
#include "render/frame_renderer.h"
#include "render/overlays.h"
#include "render/render_run.h"
#include "render_test_support.h"

namespace chipdem::render {
namespace {

using testing::testScene;

TEST(Legends, EveryColourStaysVisibleOnItsBackground) {
  for (const ColorMode& m : colorModes()) {
    const Rgb8 bg{static_cast<std::uint8_t>(std::lround(m.style.background[0] * 255)),
                  static_cast<std::uint8_t>(std::lround(m.style.background[1] * 255)),
                  static_cast<std::uint8_t>(std::lround(m.style.background[2] * 255))};
    ASSERT_FALSE(m.palette.empty()) << m.name;
    for (const Rgb8& c : m.palette)
      EXPECT_GE(rgbDistance(c, bg), kMinBackgroundContrast)
          << m.name << ": colour " << int(c.r) << "," << int(c.g) << "," << int(c.b) << " on its background";
  }
}

TEST(Legends, ColourBarTitlesFitAtEverySupportedSize) {
  const int sizes[][2] = {{160, 90}, {320, 180}, {480, 270}, {640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}};
  for (const ColorMode& m : colorModes()) {
    if (!m.has_legend) continue;
    const auto legend = m.colorize({testScene().run, testScene().frame, &testScene().bonds, std::nullopt, {}}).legend;
    ASSERT_TRUE(legend) << m.name;
    for (const auto& wh : sizes) {
      const TextBox b = legendTitleBox(legend->title, wh[0], wh[1]);
      EXPECT_GE(b.x0, 0) << m.name << " at " << wh[0] << "x" << wh[1];
      EXPECT_LE(b.x1, wh[0]) << m.name << " at " << wh[0] << "x" << wh[1];
      EXPECT_LE(b.y1, wh[1]) << m.name << " at " << wh[0] << "x" << wh[1];
      EXPECT_GT(b.x1 - b.x0, 10) << m.name << ": title not drawn";
    }
  }
}

TEST(Legends, MaterialKeyNamesItsColours) {
  const auto res = findColorMode("material")->colorize({testScene().run, testScene().frame, &testScene().bonds,
                                                        std::nullopt, {}});
  ASSERT_EQ(res.key.size(), 4u);
  EXPECT_EQ(res.key[0].label, "fibre");
  EXPECT_EQ(res.key[1].label, "matrix");
  EXPECT_EQ(res.key[2].label, "broken interface");
  for (const KeyEntry& e : res.key) {
    bool used = false;
    for (const Rgb8& c : res.rgb) used = used || c == e.color;
    EXPECT_TRUE(used) << e.label << " is in the key but on no disc";
  }
}

TEST(Ranges, AFewFastDiscsDoNotSaturateTheRest) {
  SyntheticRun s = testScene();
  for (std::size_t i = 0; i < 10; ++i) s.frame.velocity_m_per_s[i * 97] = {500.f, 0.f};
  const auto* velocity = findColorMode("velocity");
  const auto res = velocity->colorize({s.run, s.frame, nullptr, std::nullopt, {}});
  ASSERT_TRUE(res.legend);
  EXPECT_LT(res.legend->max, 20.0) << "ten discs at 500 m/s set the range";
  EXPECT_GT(res.legend->max, 0.0);
  const auto fixed = velocity->colorize({s.run, s.frame, nullptr, std::make_pair(0.0, 600.0), {}});
  EXPECT_EQ(fixed.legend->max, 600.0);
}

TEST(Ranges, RangeOptionParsesAndNamesBadInput) {
  EXPECT_EQ(parseScalarRange("0:5"), std::make_pair(0.0, 5.0));
  EXPECT_EQ(parseScalarRange(" -500 : 500 "), std::make_pair(-500.0, 500.0));
  EXPECT_EQ(parseScalarRange("1e-3:2e-3"), std::make_pair(1e-3, 2e-3));
  for (const char* bad : {"5", "5:1", "a:b", "1:1", "1:2:3", ""}) {
    try {
      parseScalarRange(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const RenderInputError& e) {
      EXPECT_NE(std::string(e.what()).find("--range"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("MIN:MAX"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace chipdem::render
