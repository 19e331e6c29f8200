// The validation set: the built-in one, the presets chosen by options, --set, and every error of
// a set that does not have the validation set's shape.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/study_cases.h"
#include "studies/validation_set.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

std::vector<std::string> idsOf(const ValidationSet& set) {
  std::vector<std::string> ids;
  for (const StudyCase& c : expandCases(set.study)) ids.push_back(c.id);
  return ids;
}

std::string errorOf(const ValidationSetOptions& options) {
  try {
    loadValidationSet(options);
  } catch (const StudyError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string fileWith(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("chipdem_validation_set_test_" + name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(ValidationSet, TheBuiltInSetAtItsPresets) {
  const ValidationSet set = loadValidationSet({});
  EXPECT_EQ(set.preset, "default");
  EXPECT_EQ(set.reference_preset, "fine");
  EXPECT_EQ(set.study.origin, kBuiltInValidationSet);
  EXPECT_EQ(idsOf(set), (std::vector<std::string>{"theta000_default", "theta045_default", "theta090_default",
                                                  "theta135_default", "theta045_fine", "theta090_fine"}));
  const auto cases = expandCases(set.study);
  for (const StudyCase& c : cases) {
    EXPECT_EQ(c.scene.tool.rake_angle_deg, 10);
    EXPECT_EQ(c.scene.cut.depth_of_cut_mm, 0.1);
    EXPECT_EQ(c.scene.specimen.margin_below_cut_mm, 0.2);
    EXPECT_EQ(c.scene.specimen.bottom_boundary, "absorbing");
  }
  EXPECT_EQ(cases[0].scene.specimen.disc_diameter_um, 7);
  EXPECT_EQ(cases[5].scene.specimen.disc_diameter_um, 3.5);
}

TEST(ValidationSet, OptionsChooseThePresets) {
  ValidationSetOptions options;
  options.preset = "preview";
  options.reference_preset = "default";
  const ValidationSet set = loadValidationSet(options);
  EXPECT_EQ(idsOf(set), (std::vector<std::string>{"theta000_preview", "theta045_preview", "theta090_preview",
                                                  "theta135_preview", "theta045_default", "theta090_default"}));
  EXPECT_EQ(expandCases(set.study)[0].scene.specimen.disc_diameter_um, 14);
  options.preset = "fine";  // the roles may swap
  EXPECT_EQ(loadValidationSet(options).preset, "fine");
}

TEST(ValidationSet, SetChangesEveryCase) {
  ValidationSetOptions options;
  options.overrides = {"cut.cut_length_mm=0.05", "cut.depth_of_cut_mm=0.06"};
  const ValidationSet set = loadValidationSet(options);
  for (const StudyCase& c : expandCases(set.study)) {
    EXPECT_EQ(c.scene.cut.cut_length_mm, 0.05);
    EXPECT_EQ(c.scene.cut.depth_of_cut_mm, 0.06);  // replaces the set's own value
  }
  // The set's six (rake, depth, two margins, two sides) and the length: each key once.
  EXPECT_EQ(set.study.overrides.size(), 7u);
}


struct OptionError {
  const char* what;
  ValidationSetOptions options;
  std::vector<const char*> expected;
};

void PrintTo(const OptionError& e, std::ostream* os) { *os << e.what; }

class ValidationSetErrors : public ::testing::TestWithParam<OptionError> {};

TEST_P(ValidationSetErrors, NameTheOptionAndWhatIsValid) {
  testing_support::expectParts(errorOf(GetParam().options), GetParam().expected);
}

ValidationSetOptions withPresets(std::optional<std::string> preset, std::optional<std::string> reference) {
  ValidationSetOptions o;
  o.preset = std::move(preset);
  o.reference_preset = std::move(reference);
  return o;
}

ValidationSetOptions withSet(const std::string& text) {
  ValidationSetOptions o;
  o.overrides = {text};
  return o;
}

ValidationSetOptions withFile(const std::string& name, const std::string& text) {
  ValidationSetOptions o;
  o.file = fileWith(name, text);
  return o;
}

const std::string kTheta = "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [45, 90]\n";
const std::string kPresetAxis = "[[axis]]\nkey = \"preset\"\nvalues = [\"preview\"]\n";

INSTANTIATE_TEST_SUITE_P(
    All, ValidationSetErrors,
    ::testing::Values(
        OptionError{"same_presets", withPresets("fine", std::nullopt), {"both \"fine\"", "--reference-preset"}},
        OptionError{"unknown_preset", withPresets("coarse", std::nullopt), {"--preset", "\"coarse\"", "\"preview\""}},
        OptionError{"unknown_reference", withPresets(std::nullopt, "finest"), {"--reference-preset", "\"finest\""}},
        OptionError{"set_swept_key", withSet("specimen.fibre_orientation_deg=30"),
                    {"--set 'specimen.fibre_orientation_deg=30'", "swept by the axis at validation.toml (built in):"}},
        OptionError{"set_out_of_range", withSet("cut.cut_length_mm=0"), {"--set 'cut.cut_length_mm=0'", "out of range"}},
        OptionError{"set_unknown_key", withSet("cut.cut_lenght_mm=0.1"), {"unknown key", "did you mean 'cut.cut_length_mm'"}},
        OptionError{"no_preset_axis", withFile("no_preset", kTheta), {"no axis over `preset`", "as share/studies/validation.toml"}},
        OptionError{"two_presets_on_the_axis",
                    withFile("two", kTheta + "[[axis]]\nkey = \"preset\"\nvalues = [\"preview\", \"default\"]\n"),
                    {"the preset axis has 2 values"}},
        OptionError{"no_also", withFile("no_also", kTheta + kPresetAxis), {"no [[also]] cases"}},
        OptionError{"also_without_preset",
                    withFile("also_theta", kTheta + kPresetAxis + "[[also]]\n\"specimen.fibre_orientation_deg\" = 0\n"),
                    {"does not name one preset"}},
        OptionError{"also_presets_differ",
                    withFile("differ", kTheta + kPresetAxis + "[[also]]\npreset = \"default\"\n[[also]]\npreset = \"fine\"\n"),
                    {"name different presets"}}),
    [](const ::testing::TestParamInfo<OptionError>& info) { return std::string(info.param.what); });

}  // namespace
}  // namespace chipdem::studies
