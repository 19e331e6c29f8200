// printScene writes valid TOML with every key; loading it gives back the identical scene.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

#include <toml++/toml.h>

#include "engine/scene/number_format.h"
#include "engine/scene/presets.h"
#include "engine/scene/scene_printer.h"
#include "engine/scene/scene_schema.h"
#include "engine/scene/scene_validation.h"
#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

namespace {

SceneSpec reloadPrinted(const SceneSpec& spec) {
  SceneSources sources;
  sources.scene_file = "printed.toml";
  sources.scene_text = printScene(spec);
  return loadScene(sources);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double readBack(const std::string& text) {
  double value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

std::string joined(const std::vector<std::string>& keys) {
  std::string text;
  for (const auto& key : keys) text += key + " ";
  return text;
}

}  // namespace

TEST(ScenePrint, ShortestNumbers) {
  EXPECT_EQ(formatShortest(7.0), "7");
  EXPECT_EQ(formatShortest(0.05), "0.05");
  EXPECT_EQ(formatShortest(3.5), "3.5");
  EXPECT_EQ(formatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatShortest(-0.0), "-0.0");
  EXPECT_EQ(formatShortest(0.0), "0");
  EXPECT_EQ(formatShortest(1e-7), "1e-07");
}

TEST(ScenePrint, HugeIntegralValuesStayFloats) {
  // 21 digits as an integer literal would overflow TOML's 64-bit integers.
  const std::string text = formatShortest(1.2345678901234568e20);
  EXPECT_NE(text.find('e'), std::string::npos) << text;
  auto parsed = toml::parse("x = " + text);
  EXPECT_TRUE(parsed["x"].is_floating_point());
  EXPECT_EQ(parsed["x"].value<double>().value(), 1.2345678901234568e20);
}

TEST(ScenePrint, RandomDoublesRoundTripThroughTheText) {
  std::mt19937_64 generator(12345);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 20000; ++i) {
    const double value = std::ldexp(mantissa(generator), exponent(generator));
    const std::string text = formatShortest(value);
    ASSERT_TRUE(sameBits(readBack(text), value)) << text;
    ASSERT_TRUE(sameBits(toml::parse("x = " + text)["x"].value<double>().value(), value)) << text;
  }
}

TEST(ScenePrint, DefaultSceneRoundTripsBitIdentical) {
  const SceneSpec original = loadScene({});
  EXPECT_EQ(joined(differingKeys(original, reloadPrinted(original))), "");
}

TEST(ScenePrint, EveryPresetRoundTripsBitIdentical) {
  for (const auto& name : presetNames()) {
    SceneSources sources;
    sources.preset = name;
    const SceneSpec original = loadScene(sources);
    const SceneSpec reloaded = reloadPrinted(original);
    EXPECT_EQ(joined(differingKeys(original, reloaded)), "") << name;
    EXPECT_EQ(reloaded.preset, name);
  }
}

TEST(ScenePrint, AwkwardValuesRoundTripBitIdentical) {
  SceneSpec spec = loadScene({});
  spec.tool.rake_angle_deg = -0.0;
  spec.tool.clearance_angle_deg = 1.0 / 3.0;
  spec.specimen.disc_diameter_um = std::nextafter(7.0, 8.0);
  spec.specimen.fibre_orientation_deg = std::nextafter(180.0, 0.0);
  spec.specimen.fibre_volume_fraction = 0.1 + 0.2;
  spec.numerics.global_damping_per_us = 1e-300;
  spec.numerics.threads = 7;
  spec.bonds.fibre.tensile_strength_MPa = 3099.9999999999995;
  spec.cut.cut_length_mm = 123456789.123;
  spec.tool.friction_coefficient = 0;
  ASSERT_NO_THROW(validateScene(spec));
  const SceneSpec reloaded = reloadPrinted(spec);
  EXPECT_EQ(joined(differingKeys(spec, reloaded)), "");
  EXPECT_TRUE(std::signbit(reloaded.tool.rake_angle_deg));
}

TEST(ScenePrint, DifferingKeysSeesASingleBit) {
  // The round-trip tests rely on this comparison being bitwise.
  SceneSpec a = loadScene({}), b = a;
  b.tool.rake_angle_deg = std::nextafter(a.tool.rake_angle_deg, 100.0);
  EXPECT_EQ(differingKeys(a, b), std::vector<std::string>{"tool.rake_angle_deg"});
  b = a;
  b.tool.rake_angle_deg = -0.0;
  a.tool.rake_angle_deg = 0.0;
  EXPECT_EQ(differingKeys(a, b), std::vector<std::string>{"tool.rake_angle_deg"});
}

TEST(ScenePrint, PrintedTextHasEveryKeyOnceGroupedByTable) {
  const std::string text = printScene(loadScene({}));
  const toml::table table = toml::parse(text);
  size_t leaves = 0;
  for (const auto& key : sceneSchema()) {
    EXPECT_TRUE(table.at_path(key.key).is_value()) << key.key;
    ++leaves;
  }
  EXPECT_EQ(leaves, sceneSchema().size());
  EXPECT_NE(text.find("[tool]\n"), std::string::npos);
  EXPECT_NE(text.find("[bonds.interface]\n"), std::string::npos);
  EXPECT_NE(text.find("\ndisc_diameter_um = 7\n"), std::string::npos);
}

TEST(ScenePrint, EachKeyHasItsDescriptionCommentAbove) {
  const std::string text = printScene(loadScene({}));
  const std::string line = "\nrake_angle_deg = 10\n";
  const auto at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  const auto comment_start = text.rfind("\n#", at - 1);
  const std::string comment = text.substr(comment_start + 1, at - comment_start - 1);
  EXPECT_NE(comment.find("deg"), std::string::npos) << comment;
  EXPECT_NE(comment.find("[-45, 60]"), std::string::npos) << comment;
}
