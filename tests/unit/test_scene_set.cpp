// --set key=value: parsed by the key's type; malformed input names --set and the text.
#include <gtest/gtest.h>

#include "engine/scene/set_override.h"
#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

namespace {

std::string setError(const std::string& text) {
  try {
    parseSetOverride(text);
  } catch (const SceneError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a SceneError for --set '" << text << "'";
  return "";
}

}  // namespace

TEST(SceneSet, MissingEqualsSign) {
  const std::string message = setError("tool.rake_angle_deg");
  EXPECT_CONTAINS(message, "--set 'tool.rake_angle_deg'");
  EXPECT_CONTAINS(message, "key=value");
}

TEST(SceneSet, MissingKey) { EXPECT_CONTAINS(setError("=3"), "--set '=3'"); }

TEST(SceneSet, MissingValue) {
  const std::string message = setError("a.b.c=");
  EXPECT_CONTAINS(message, "--set 'a.b.c='");
  EXPECT_CONTAINS(message, "no value");
}

TEST(SceneSet, BlankValueIsMissing) { EXPECT_CONTAINS(setError("tool.rake_angle_deg=   "), "no value"); }

TEST(SceneSet, UnknownKeySuggestsTheClosest) {
  const std::string message = setError("cut.depth_of_cut_m=0.1");
  EXPECT_CONTAINS(message, "--set 'cut.depth_of_cut_m=0.1'");
  EXPECT_CONTAINS(message, "unknown key 'cut.depth_of_cut_m'");
  EXPECT_CONTAINS(message, "did you mean 'cut.depth_of_cut_mm'?");
}

TEST(SceneSet, TableNameIsNotAKey) { EXPECT_CONTAINS(setError("tool=3"), "unknown key 'tool'"); }

TEST(SceneSet, TextWhereANumberIsExpected) {
  const std::string message = setError("tool.rake_angle_deg=abc");
  EXPECT_CONTAINS(message, "--set 'tool.rake_angle_deg=abc'");
  EXPECT_CONTAINS(message, "tool.rake_angle_deg = 'abc'");
  EXPECT_CONTAINS(message, "[-45, 60]");
}

TEST(SceneSet, TrailingGarbageAfterANumber) {
  EXPECT_CONTAINS(setError("tool.rake_angle_deg=10deg"), "'10deg'");
  EXPECT_CONTAINS(setError("tool.rake_angle_deg=1 0"), "'1 0'");
}

TEST(SceneSet, FractionForAnIntegerKeyIsRejectedOnLoad) {
  const std::string message = loadError(fromSets({"numerics.threads=2.5"}));
  EXPECT_CONTAINS(message, "--set 'numerics.threads=2.5'");
  EXPECT_CONTAINS(message, "not an integer");
}

TEST(SceneSet, OutOfRangeValueNamesTheRange) {
  const std::string message = loadError(fromSets({"tool.clearance_angle_deg=0"}));
  EXPECT_CONTAINS(message, "--set 'tool.clearance_angle_deg=0'");
  EXPECT_CONTAINS(message, "tool.clearance_angle_deg = 0");
  EXPECT_CONTAINS(message, "(0, 45]");
}

TEST(SceneSet, NumbersInTheirUsualForms) {
  const SceneSpec spec = loadScene(fromSets({"tool.rake_angle_deg=-5", "cut.cut_length_mm=+0.25",
                                              "cut.start_gap_um=1e1", "specimen.fibre_orientation_deg=90",
                                              "numerics.threads=8", " tool.edge_radius_um = 2.5 "}));
  EXPECT_EQ(spec.tool.rake_angle_deg, -5.0);
  EXPECT_EQ(spec.cut.cut_length_mm, 0.25);
  EXPECT_EQ(spec.cut.start_gap_um, 10.0);
  EXPECT_EQ(spec.specimen.fibre_orientation_deg, 90.0);
  EXPECT_EQ(spec.numerics.threads, 8);
  EXPECT_EQ(spec.tool.edge_radius_um, 2.5);
}

TEST(SceneSet, NamesWithAndWithoutQuotes) {
  EXPECT_EQ(loadScene(fromSets({"bonds.law=beam"})).bonds.law, "beam");
  EXPECT_EQ(loadScene(fromSets({"bonds.law=\"beam\""})).bonds.law, "beam");
  EXPECT_EQ(loadScene(fromSets({"contacts.normal_law='linear-dashpot'"})).contacts.normal_law, "linear-dashpot");
  EXPECT_CONTAINS(loadError(fromSets({"bonds.law=\"spring\""})), "one of \"beam\"");
}

TEST(SceneSet, LaterOverridesWin) {
  const SceneSpec spec = loadScene(fromSets({"tool.rake_angle_deg=5", "tool.rake_angle_deg=-7"}));
  EXPECT_EQ(spec.tool.rake_angle_deg, -7.0);
}

TEST(SceneSet, ValueMayContainAnEqualsSignOnlyAfterTheFirst) {
  // Only the first '=' splits; the rest belongs to the value (and is not a number here).
  EXPECT_CONTAINS(setError("tool.rake_angle_deg==3"), "'=3'");
}
