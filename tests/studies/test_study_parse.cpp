// Study files: ranges, lists, grids, zips, case ids, and every error path (each names the file,
// the line and the key before any case runs).
#include <gtest/gtest.h>

#include <string>

#include "studies/case_id.h"
#include "studies/study_cases.h"
#include "studies/study_definition.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

using testing_support::errorOf;
using testing_support::idsOf;
using testing_support::parse;

double number(const SceneValue& v) {
  return std::holds_alternative<double>(v) ? std::get<double>(v) : static_cast<double>(std::get<long long>(v));
}

TEST(StudyRange, IncludesStopAndRoundsSteps) {
  const SourceLocation here{"t", 1, 1};
  EXPECT_EQ(expandRange(0, 165, 15, here).size(), 12u);
  EXPECT_EQ(expandRange(0, 165, 15, here).back(), 165);
  const auto tenths = expandRange(0.1, 0.3, 0.1, here);
  ASSERT_EQ(tenths.size(), 3u);
  EXPECT_EQ(tenths[2], 0.3);  // not 0.30000000000000004
  EXPECT_EQ(expandRange(20, -5, -5, here).size(), 6u);
  EXPECT_EQ(expandRange(0, 10, 4, here), (std::vector<double>{0, 4, 8}));  // stop not on a step
  EXPECT_EQ(expandRange(3, 3, 1, here), (std::vector<double>{3}));
}

TEST(StudyParse, RangeAxisOverOrientation) {
  const StudyDefinition s = parse(
      "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nstart = 0\nstop = 165\nstep = 15\n");
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_EQ(s.axes[0].key->key, "specimen.fibre_orientation_deg");
  ASSERT_EQ(s.axes[0].values.size(), 12u);
  EXPECT_EQ(number(s.axes[0].values[3].value), 45);
  EXPECT_EQ(s.name, "study");
}

TEST(StudyParse, OverridesQuotedOrNestedAndPreset) {
  const StudyDefinition s = parse(
      "name = \"x\"\npreset = \"preview\"\n[overrides]\n\"cut.cut_length_mm\" = 0.06\ntool.rake_angle_deg = 5\n"
      "[overrides.bonds.matrix]\ntensile_strength_MPa = 80\n");
  ASSERT_EQ(s.overrides.size(), 3u);  // sorted by key (toml++ tables are ordered maps)
  EXPECT_EQ(s.overrides[0].key->key, "bonds.matrix.tensile_strength_MPa");
  EXPECT_EQ(s.overrides[1].key->key, "cut.cut_length_mm");
  EXPECT_EQ(s.overrides[2].key->key, "tool.rake_angle_deg");
  const auto cases = expandCases(s);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].id, "base");
  EXPECT_EQ(cases[0].scene.preset, "preview");
  EXPECT_EQ(cases[0].scene.cut.cut_length_mm, 0.06);
  EXPECT_EQ(cases[0].scene.tool.rake_angle_deg, 5);
  EXPECT_EQ(cases[0].scene.bonds.matrix.tensile_strength_MPa, 80);
}

TEST(StudyParse, GridVariesTheLastAxisFastestAndIdsPutNamedAxesFirst) {
  const auto ids = idsOf(
      "[[axis]]\nkey = \"cut.depth_of_cut_mm\"\nvalues = [0.05, 0.1]\n"
      "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [-5, 10]\n"
      "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [45]\n");
  EXPECT_EQ(ids, (std::vector<std::string>{"theta045_rake-5_doc0.05", "theta045_rake10_doc0.05",
                                           "theta045_rake-5_doc0.10", "theta045_rake10_doc0.10"}));
}

TEST(StudyParse, ZipPairsValues) {
  const auto cases = expandCases(parse(
      "combine = \"zip\"\n[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [0, 90]\n"
      "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [0, 20]\n"));
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].id, "theta000_rake0");
  EXPECT_EQ(cases[1].id, "theta090_rake20");
  EXPECT_EQ(cases[1].scene.specimen.fibre_orientation_deg, 90);
  EXPECT_EQ(cases[1].scene.tool.rake_angle_deg, 20);
}

TEST(StudyParse, BaseSceneFileRelativeToTheStudy) {
  const StudyDefinition s = parseStudy("scene = \"share/scenes/default.toml\"\n", "s.toml", CHIPDEM_SOURCE_DIR);
  ASSERT_TRUE(s.scene_file);
  EXPECT_NE(s.scene_file->find("share/scenes/default.toml"), std::string::npos);
}

TEST(StudyCaseId, FormatsNamedAndOtherKeys) {
  EXPECT_EQ(caseId({{"specimen.fibre_orientation_deg", SceneValue{22.5}}}), "theta022.5");
  EXPECT_EQ(caseId({{"cut.depth_of_cut_mm", SceneValue{0.125}}}), "doc0.125");
  EXPECT_EQ(caseId({{"cut.depth_of_cut_mm", SceneValue{0.2}}, {"tool.rake_angle_deg", SceneValue{10LL}},
                    {"specimen.fibre_orientation_deg", SceneValue{45.0}}}),
            "theta045_rake10_doc0.20");
  EXPECT_EQ(axisAbbreviation("tool.edge_radius_um"), "teru");
  EXPECT_EQ(axisAbbreviation("bonds.matrix.tensile_strength_MPa"), "bmtsm");
  EXPECT_EQ(caseId({{"tool.edge_radius_um", SceneValue{2.5}}, {"bonds.law", SceneValue{std::string("beam")}}}),
            "teru2.5_blbeam");
  EXPECT_EQ(caseId({}), "base");
}

using testing_support::ErrorCase;

class StudyErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(StudyErrors, NameFileLineKeyAndWhatIsValid) { testing_support::expectParts(errorOf(GetParam().text), GetParam().expected); }

const std::string kRake = "[[axis]]\nkey = \"tool.rake_angle_deg\"\n";
const std::string kOne = "combine = \"one-at-a-time\"\n";
const std::string kThetaAxis = "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [45, 90]\n";
const std::string kDiscKnob =
    "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7, 3.5]\nbase = 7\nreference = 3.5\n";

INSTANTIATE_TEST_SUITE_P(
    All, StudyErrors,
    ::testing::Values(
        ErrorCase{"unknown_axis_key", "[[axis]]\nkey = \"tool.rake_angel_deg\"\nvalues = [1]\n",
                  {"study.toml:2:7", "unknown scene key 'tool.rake_angel_deg'", "did you mean 'tool.rake_angle_deg'"}},
        ErrorCase{"value_out_of_range", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [0, 75]\n",
                  {"study.toml:3:14", "tool.rake_angle_deg = 75 is out of range", "[-45, 60]"}},
        ErrorCase{"range_value_out_of_range",
                  "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nstart = 0\nstop = 180\nstep = 45\n",
                  {"study.toml:5:8", "specimen.fibre_orientation_deg = 180 is out of range", "[0, 180)"}},
        ErrorCase{"empty_range", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nstart = 10\nstop = 0\nstep = 5\n",
                  {"study.toml:5:8", "empty range", "start = 10", "stop = 0"}},
        ErrorCase{"zero_step", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nstart = 0\nstop = 10\nstep = 0\n",
                  {"study.toml:5:8", "step = 0"}},
        ErrorCase{"empty_values", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = []\n",
                  {"study.toml:3:10", "empty 'values' list", "tool.rake_angle_deg"}},
        ErrorCase{"wrong_type", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [\"ten\"]\n",
                  {"study.toml:3:11", "tool.rake_angle_deg", "\"ten\""}},
        ErrorCase{"bad_name", "[[axis]]\nkey = \"bonds.law\"\nvalues = [\"spring\"]\n",
                  {"study.toml:3:11", "bonds.law", "\"spring\"", "beam"}},
        ErrorCase{"missing_range_part", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nstart = 0\nstop = 10\n",
                  {"study.toml:1:1", "no 'step'"}},
        ErrorCase{"values_and_range",
                  "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [1]\nstart = 0\nstop = 1\nstep = 1\n",
                  {"both 'values' and a start/stop/step range"}},
        ErrorCase{"axis_without_key", "[[axis]]\nvalues = [1]\n", {"study.toml:1:1", "no 'key'"}},
        ErrorCase{"unknown_axis_entry", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalue = [1]\n",
                  {"study.toml:3:1", "unknown axis key 'value'", "did you mean 'values'"}},
        ErrorCase{"unknown_top_level", "combin = \"zip\"\n",
                  {"study.toml:1:1", "unknown study key 'combin'", "did you mean 'combine'", "valid keys"}},
        ErrorCase{"bad_combine", "combine = \"cross\"\n", {"study.toml:1:11", "\"grid\", \"zip\" or \"one-at-a-time\""}},
        ErrorCase{"zip_lengths",
                  "combine = \"zip\"\n[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [0, 10]\n"
                  "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [0, 10, 20]\n",
                  {"study.toml:6:7", "equal length", "3 values"}},
        ErrorCase{"unknown_override", "[overrides]\n\"tool.rake\" = 3\n",
                  {"study.toml:2:1", "unknown scene key 'tool.rake'"}},
        ErrorCase{"override_out_of_range", "[overrides]\n\"cut.cutting_speed_m_per_s\" = -1\n",
                  {"study.toml:2:31", "cut.cutting_speed_m_per_s = -1 is out of range", "(0, 1000]"}},
        ErrorCase{"key_twice", "[overrides]\n\"tool.rake_angle_deg\" = 3\n[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [1]\n",
                  {"study.toml:4:7", "already set at study.toml:2:25"}},
        ErrorCase{"bad_preset", "preset = \"coarse\"\n", {"study.toml:1:10", "preset", "\"coarse\"", "preview"}},
        ErrorCase{"missing_scene_file", "scene = \"no/such.toml\"\n", {"study.toml:1:9", "no such file"}},
        ErrorCase{"syntax", "[[axis]\nkey = 1\n", {"study.toml:1:", "TOML syntax error"}},
        ErrorCase{"inconsistent_case",
                  "[overrides]\n\"tool.clearance_angle_deg\" = 40\n[[axis]]\nkey = \"tool.rake_angle_deg\"\n"
                  "values = [10, 50]\n",
                  {"case rake50", "inconsistent scene", "set at study.toml:5:15", "set at study.toml:2:30"}},
        ErrorCase{"duplicate_ids", "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [10, 10.0]\n",
                  {"two cases have the id rake10"}}),
    testing_support::errorCaseName);


// `base` and `reference` (combine = "one-at-a-time", accuracy references).
INSTANTIATE_TEST_SUITE_P(
    OneAtATime, StudyErrors,
    ::testing::Values(
        ErrorCase{"base_not_a_value", kOne + "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7]\nbase = 3.5\n",
                  {"study.toml:5:8", "base = 3.5", "specimen.disc_diameter_um", "not one of its values (14, 7)"}},
        ErrorCase{"reference_not_a_value",
                  kOne + "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7]\nbase = 7\nreference = 1\n",
                  {"study.toml:6:13", "reference = 1", "not one of its values"}},
        ErrorCase{"base_out_of_range",
                  kOne + "[[axis]]\nkey = \"numerics.time_step_safety_factor\"\nvalues = [0.5]\nbase = 3\n",
                  {"study.toml:5:8", "numerics.time_step_safety_factor = 3 is out of range", "(0, 2]"}},
        ErrorCase{"base_wrong_type", kOne + "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [7]\nbase = \"7\"\n",
                  {"study.toml:5:8", "specimen.disc_diameter_um"}},
        ErrorCase{"no_knob", kOne + kThetaAxis, {"study.toml:1:11", "needs at least one axis with a 'base'"}},
        ErrorCase{"base_in_grid", "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7]\nbase = 7\n",
                  {"study.toml:4:8", "'base'", "only combine = \"one-at-a-time\""}},
        ErrorCase{"reference_in_zip",
                  "combine = \"zip\"\n[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [14, 7]\nreference = 7\n",
                  {"study.toml:5:13", "'reference'", "\"zip\""}},
        ErrorCase{"reference_on_crossed_axis",
                  kOne + kDiscKnob + "[[axis]]\nkey = \"tool.rake_angle_deg\"\nvalues = [0, 10]\nreference = 0\n",
                  {"study.toml:10:13", "'reference' but no 'base'"}},
        ErrorCase{"misspelt_base", kOne + "[[axis]]\nkey = \"specimen.disc_diameter_um\"\nvalues = [7]\nbsae = 7\n",
                  {"study.toml:5:1", "unknown axis key 'bsae'", "did you mean 'base'"}}),
    testing_support::errorCaseName);

}  // namespace
}  // namespace chipdem::studies
