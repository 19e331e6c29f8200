// Every way a scene file can be wrong gives a SceneError that says where, which key, which
// value, and what would be valid.
#include <gtest/gtest.h>

#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

TEST(SceneErrors, SyntaxErrorNamesFileLineAndColumn) {
  const std::string message = loadFileError("syntax.toml",
                                            "[tool]\n"
                                            "rake_angle_deg = 10\n"
                                            "clearance_angle_deg = = 7\n");
  EXPECT_CONTAINS(message, "syntax.toml:3:");
  EXPECT_CONTAINS(message, "TOML syntax error");
}

TEST(SceneErrors, UnterminatedTableHeaderIsASyntaxError) {
  const std::string message = loadFileError("header.toml", "\n\n[tool\nrake_angle_deg = 10\n");
  EXPECT_CONTAINS(message, "header.toml:3:");
}

TEST(SceneErrors, UnknownKeySuggestsTheClosestKey) {
  const std::string message = loadFileError("typo.toml", "[tool]\nrake_angel_deg = 12\n");
  EXPECT_CONTAINS(message, "typo.toml:2:1");
  EXPECT_CONTAINS(message, "unknown key 'tool.rake_angel_deg'");
  EXPECT_CONTAINS(message, "12");
  EXPECT_CONTAINS(message, "did you mean 'tool.rake_angle_deg'?");
}

TEST(SceneErrors, KeyInTheWrongTableSuggestsWhereItBelongs) {
  const std::string message = loadFileError("wrong_table.toml", "[cut]\nedge_radius_um = 3\n");
  EXPECT_CONTAINS(message, "wrong_table.toml:2:1");
  EXPECT_CONTAINS(message, "did you mean 'tool.edge_radius_um'?");
}

TEST(SceneErrors, UnknownKeyFarFromAnyListsTheTablesKeys) {
  const std::string message = loadFileError("far.toml", "[output]\nvideo_codec = \"h264\"\n");
  EXPECT_CONTAINS(message, "far.toml:2:1");
  EXPECT_CONTAINS(message, "'output.video_codec'");
  EXPECT_CONTAINS(message, "frame_interval_us");
  EXPECT_NOT_CONTAINS(message, "did you mean");
}

TEST(SceneErrors, UnknownTableSuggestsTheClosestTable) {
  const std::string message = loadFileError("table.toml", "[specimen]\ndisc_diameter_um = 7\n\n[tol]\nrake_angle_deg = 5\n");
  EXPECT_CONTAINS(message, "table.toml:4:");
  EXPECT_CONTAINS(message, "unknown table [tol]");
  EXPECT_CONTAINS(message, "did you mean [tool]?");
}

TEST(SceneErrors, UnknownSubTableSuggestsTheClosestSubTable) {
  const std::string message = loadFileError("sub.toml", "[bonds.fiber]\nyoungs_modulus_GPa = 200\n");
  EXPECT_CONTAINS(message, "sub.toml:1:");
  EXPECT_CONTAINS(message, "did you mean [bonds.fibre]?");
}

TEST(SceneErrors, StringWhereANumberIsExpected) {
  const std::string message = loadFileError("type.toml", "[tool]\nrake_angle_deg = \"ten\"\n");
  EXPECT_CONTAINS(message, "type.toml:2:18");
  EXPECT_CONTAINS(message, "tool.rake_angle_deg");
  EXPECT_CONTAINS(message, "\"ten\"");
  EXPECT_CONTAINS(message, "[-45, 60]");
}

TEST(SceneErrors, BooleanAndArrayAreWrongTypes) {
  EXPECT_CONTAINS(loadFileError("bool.toml", "[cut]\ncut_length_mm = true\n"), "bool.toml:2:17");
  EXPECT_CONTAINS(loadFileError("array.toml", "[cut]\ncut_length_mm = [1, 2]\n"), "cut.cut_length_mm = an array");
}

TEST(SceneErrors, ATableGivenAsAValueIsAnError) {
  const std::string message = loadFileError("tablevalue.toml", "tool = 5\n");
  EXPECT_CONTAINS(message, "tablevalue.toml:1:");
  EXPECT_CONTAINS(message, "'tool' is a table");
}

TEST(SceneErrors, AKeyGivenAsATableIsAnError) {
  const std::string message = loadFileError("keytable.toml", "[tool.rake_angle_deg]\nvalue = 3\n");
  EXPECT_CONTAINS(message, "tool.rake_angle_deg = a table");
}

TEST(SceneErrors, IntegerIsAcceptedWhereADoubleIsExpected) {
  TempSceneFile file("integer.toml", "[tool]\nrake_angle_deg = 12\n");
  EXPECT_EQ(loadScene(fromFile(file.path())).tool.rake_angle_deg, 12.0);
}

TEST(SceneErrors, FractionWhereAnIntegerIsExpected) {
  const std::string message = loadFileError("threads.toml", "[numerics]\nthreads = 2.5\n");
  EXPECT_CONTAINS(message, "threads.toml:2:11");
  EXPECT_CONTAINS(message, "numerics.threads = 2.5 is not an integer");
  EXPECT_CONTAINS(message, "[0, 4096]");
}

TEST(SceneErrors, OutOfRangeValueNamesLineKeyValueAndRange) {
  const std::string message = loadFileError("range.toml",
                                            "# comment\n"
                                            "[tool]\n"
                                            "clearance_angle_deg = 5\n"
                                            "rake_angle_deg = 75\n");
  EXPECT_CONTAINS(message, "range.toml:4:18");
  EXPECT_CONTAINS(message, "tool.rake_angle_deg = 75");
  EXPECT_CONTAINS(message, "out of range");
  EXPECT_CONTAINS(message, "[-45, 60]");
}

TEST(SceneErrors, NanAndInfinityAreRejectedWithTheRange) {
  const std::string nan_message = loadFileError("nan.toml", "[specimen]\nfibre_volume_fraction = nan\n");
  EXPECT_CONTAINS(nan_message, "nan.toml:2:25");
  EXPECT_CONTAINS(nan_message, "specimen.fibre_volume_fraction = nan");
  EXPECT_CONTAINS(nan_message, "(0, 1]");
  const std::string inf_message = loadFileError("inf.toml", "[cut]\ncut_length_mm = inf\n");
  EXPECT_CONTAINS(inf_message, "cut.cut_length_mm = inf is not a finite number");
  EXPECT_CONTAINS(inf_message, "> 0");
}

TEST(SceneErrors, UnknownPresetInTheFile) {
  const std::string message = loadFileError("preset.toml", "preset = \"fast\"\n");
  EXPECT_CONTAINS(message, "preset.toml:1:10");
  EXPECT_CONTAINS(message, "\"fast\"");
  EXPECT_CONTAINS(message, "preview default fine");
}

TEST(SceneErrors, UnknownExplicitPresetSuggestsAKnownOne) {
  SceneSources sources;
  sources.preset = "fien";
  const std::string message = loadError(sources);
  EXPECT_CONTAINS(message, "--preset");
  EXPECT_CONTAINS(message, "unknown preset \"fien\"");
  EXPECT_CONTAINS(message, "did you mean \"fine\"?");
}

TEST(SceneErrors, PresetThatIsNotAString) {
  const std::string message = loadFileError("preset_type.toml", "preset = 2\n");
  EXPECT_CONTAINS(message, "preset_type.toml:1:10");
  EXPECT_CONTAINS(message, "preset = 2");
}

TEST(SceneErrors, UnknownLawNames) {
  const std::string bond = loadFileError("law.toml", "[bonds]\nlaw = \"bean\"\n");
  EXPECT_CONTAINS(bond, "law.toml:2:7");
  EXPECT_CONTAINS(bond, "bonds.law = \"bean\"");
  EXPECT_CONTAINS(bond, "did you mean \"beam\"?");
  EXPECT_CONTAINS(bond, "one of \"beam\"");
  const std::string normal = loadFileError("normal.toml", "[contacts]\nnormal_law = \"herz\"\n");
  EXPECT_CONTAINS(normal, "one of \"linear-dashpot\", \"hertz\"");
  EXPECT_CONTAINS(normal, "did you mean \"hertz\"?");
  EXPECT_CONTAINS(loadFileError("tangential.toml", "[contacts]\ntangential_law = \"coulomb\"\n"), "one of \"incremental-coulomb\"");
  EXPECT_CONTAINS(loadFileError("cohesive.toml", "[contacts]\ncohesive_law = \"jkr\"\n"), "one of \"none\"");
}

TEST(SceneErrors, MissingSceneFileIsAnError) {
  const std::string message = loadError(fromFile("/nonexistent/dir/scene.toml"));
  EXPECT_CONTAINS(message, "/nonexistent/dir/scene.toml");
  EXPECT_CONTAINS(message, "cannot read");
}

TEST(SceneErrors, ErrorInAnOverrideAfterAValidFileNamesTheOverride) {
  const std::string message = loadFileError("fine.toml", "[tool]\nrake_angle_deg = 12\n", {"tool.rake_angle_deg=61"});
  EXPECT_CONTAINS(message, "--set 'tool.rake_angle_deg=61'");
  EXPECT_CONTAINS(message, "[-45, 60]");
  EXPECT_NOT_CONTAINS(message, "fine.toml");
}
