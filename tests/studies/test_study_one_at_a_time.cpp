// combine = "one-at-a-time": the case list (base point, each knob's other values, crossed axes
// as a grid), the ids, each case's scene (the errors of `base` / `reference` are with the other
// study errors in test_study_parse.cpp).
#include <gtest/gtest.h>

#include <string>

#include "studies/study_cases.h"
#include "studies/study_definition.h"

namespace chipdem::studies {
namespace {

StudyDefinition parse(const std::string& text) { return parseStudy(text, "study.toml", CHIPDEM_SOURCE_DIR); }

const std::string kTheta = "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [45, 90]\n";
const std::string kDisc =
    "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7, 3.5]\nbase = 7\nreference = 3.5\n";
const std::string kSafety =
    "[[axis]]\nkey = \"numerics.time_step_safety_factor\"\nvalues = [0.5, 0.25]\nbase = 0.5\nreference = 0.25\n";

TEST(StudyOneAtATime, BaseThenEachKnobsOtherValuesPerCrossedPoint) {
  const StudyDefinition s = parse("combine = \"one-at-a-time\"\n" + kTheta + kDisc + kSafety);
  ASSERT_EQ(s.combine, Combine::kOneAtATime);
  ASSERT_TRUE(s.axes[1].base && s.axes[1].reference);
  EXPECT_EQ(s.axes[1].base->index, 1u);
  EXPECT_EQ(s.axes[1].reference->index, 2u);
  EXPECT_FALSE(s.axes[0].isKnob());
  EXPECT_TRUE(s.hasAccuracyReference());
  const auto cases = expandCases(s);
  std::vector<std::string> ids;
  for (const StudyCase& c : cases) ids.push_back(c.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"theta045_base", "theta045_sddu14", "theta045_sddu3.5", "theta045_ntssf0.25",
                                           "theta090_base", "theta090_sddu14", "theta090_sddu3.5", "theta090_ntssf0.25"}));
  // Every case names every axis; the knobs not varied sit at their base.
  const StudyCase& c = cases[3];
  ASSERT_EQ(c.parameters.size(), 3u);
  EXPECT_EQ(c.parameters[0].second, SceneValue{45LL});
  EXPECT_EQ(c.parameters[1].second, SceneValue{7LL});
  EXPECT_EQ(c.parameters[2].second, SceneValue{0.25});
  EXPECT_EQ(c.scene.specimen.disc_diameter_um, 7);
  EXPECT_EQ(c.scene.numerics.time_step_safety_factor, 0.25);
  EXPECT_EQ(cases[5].scene.specimen.fibre_orientation_deg, 90);
  EXPECT_EQ(cases[5].scene.specimen.disc_diameter_um, 14);
  EXPECT_EQ(cases[5].scene.numerics.time_step_safety_factor, 0.5);
}

TEST(StudyOneAtATime, WithoutCrossedAxesTheBaseCaseIsBase) {
  std::vector<std::string> ids;
  for (const StudyCase& c : expandCases(parse("combine = \"one-at-a-time\"\n" + kSafety))) ids.push_back(c.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"base", "ntssf0.25"}));
}

TEST(StudyOneAtATime, BaseMatchesAnIntegerOrRealSpellingOfTheValue) {
  const StudyDefinition s = parse("combine = \"one-at-a-time\"\n[[axis]]\nkey = \"specimen.disc_diameter_um\"\n"
                                  "values = [14, 7]\nbase = 7.0\n");
  EXPECT_EQ(s.axes[0].base->index, 1u);
  EXPECT_FALSE(s.hasAccuracyReference());
}

TEST(StudyOneAtATime, FlagKnobTakesTomlBooleans) {
  const auto cases = expandCases(parse("combine = \"one-at-a-time\"\n[[axis]]\nkey = \"numerics.sleep_far_field\"\n"
                                       "values = [false, true]\nbase = false\nreference = false\n"));
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].id, "base");
  EXPECT_FALSE(cases[0].scene.numerics.sleep_far_field);
  EXPECT_EQ(cases[1].id, "nsfftrue");
  EXPECT_TRUE(cases[1].scene.numerics.sleep_far_field);
}

TEST(StudyGridReference, AllowedOnAnyGridAxis) {
  const StudyDefinition s = parse(kTheta + "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [0, 10]\nreference = 0\n");
  EXPECT_EQ(s.axes[1].reference->index, 0u);
  EXPECT_EQ(expandCases(s).size(), 4u);
}

}  // namespace
}  // namespace chipdem::studies
