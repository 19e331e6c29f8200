// `[[also]]`: further grids of a study over other values of some axes, their case order and ids,
// an axis over `preset`, and every error path.
#include <gtest/gtest.h>

#include <string>

#include "studies/study_cases.h"
#include "studies/study_definition.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

using testing_support::errorOf;
using testing_support::idsOf;
using testing_support::parse;

const std::string kThetaAndPreset =
    "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [0, 45, 90]\n"
    "[[axis]]\nkey = \"preset\"\nvalues = [\"preview\"]\n";

TEST(StudyAlso, AddsItsGridAfterTheMainOne) {
  const auto cases = expandCases(parse(kThetaAndPreset +
                                       "[[also]]\n\"specimen.fibre_orientation_deg\" = [45, 90]\npreset = [\"default\"]\n"));
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].id, "theta000_preview");
  EXPECT_EQ(cases[3].id, "theta045_default");
  EXPECT_EQ(cases[4].id, "theta090_default");
  EXPECT_EQ(cases[4].scene.preset, "default");
  EXPECT_EQ(cases[4].scene.specimen.disc_diameter_um, 7);
  EXPECT_EQ(cases[0].scene.specimen.disc_diameter_um, 14);
  ASSERT_EQ(cases[4].parameters.size(), 2u);  // every case names every axis
  EXPECT_EQ(std::get<std::string>(cases[4].parameters[1].second), "default");
}

TEST(StudyAlso, AxesItDoesNotNameKeepAllTheirValues) {
  EXPECT_EQ(idsOf(kThetaAndPreset + "[[also]]\npreset = \"fine\"\n"),
            (std::vector<std::string>{"theta000_preview", "theta045_preview", "theta090_preview", "theta000_fine",
                                      "theta045_fine", "theta090_fine"}));
}

TEST(StudyAlso, NestedKeysAndSeveralTables) {
  EXPECT_EQ(idsOf(kThetaAndPreset + "[[also]]\nspecimen.fibre_orientation_deg = 45\npreset = \"default\"\n"
                                    "[[also]]\nspecimen.fibre_orientation_deg = [90]\npreset = \"fine\"\n"),
            (std::vector<std::string>{"theta000_preview", "theta045_preview", "theta090_preview", "theta045_default",
                                      "theta090_fine"}));
}

TEST(StudyAlso, TheValidationSetHasSixCases) {
  const StudyDefinition s = loadStudyFile(std::string(CHIPDEM_SOURCE_DIR) + "/share/studies/validation.toml");
  std::vector<std::string> ids;
  for (const StudyCase& c : expandCases(s)) ids.push_back(c.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"theta000_default", "theta045_default", "theta090_default",
                                           "theta135_default", "theta045_fine", "theta090_fine"}));
}

using AlsoError = testing_support::ErrorCase;

class StudyAlsoErrors : public ::testing::TestWithParam<AlsoError> {};

TEST_P(StudyAlsoErrors, NameFileLineKeyAndWhatIsValid) {
  testing_support::expectParts(errorOf(GetParam().text), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    All, StudyAlsoErrors,
    ::testing::Values(
        AlsoError{"not_an_axis", kThetaAndPreset + "[[also]]\n\"tool.rake_angle_deg\" = [5]\n",
                  {"study.toml:8:1", "'tool.rake_angle_deg', which is not an axis", "specimen.fibre_orientation_deg, preset"}},
        AlsoError{"value_out_of_range", kThetaAndPreset + "[[also]]\n\"specimen.fibre_orientation_deg\" = [200]\n",
                  {"study.toml:8:37", "specimen.fibre_orientation_deg = 200 is out of range"}},
        AlsoError{"unknown_preset", kThetaAndPreset + "[[also]]\npreset = \"coarse\"\n",
                  {"study.toml:8:10", "\"coarse\"", "preview"}},
        AlsoError{"empty", kThetaAndPreset + "[[also]]\n", {"study.toml:7:1", "names no axis"}},
        AlsoError{"twice", kThetaAndPreset + "[[also]]\n\"specimen.fibre_orientation_deg\" = 45\n[also.specimen]\nfibre_orientation_deg = 90\n",
                  {"names specimen.fibre_orientation_deg twice"}},
        AlsoError{"not_grid", "combine = \"zip\"\n" + kThetaAndPreset + "[[also]]\npreset = \"fine\"\n",
                  {"study.toml:8:1", "needs combine = \"grid\""}},
        AlsoError{"repeats_a_case", kThetaAndPreset + "[[also]]\npreset = \"preview\"\n",
                  {"two cases have the id theta000_preview"}}),
    testing_support::errorCaseName);

}  // namespace
}  // namespace chipdem::studies
