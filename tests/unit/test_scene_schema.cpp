// The schema and default.toml describe the same keys; every key's range is enforced and
// matches its physical meaning.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "embedded_default_scene.h"
#include "engine/laws/law_names.h"
#include "engine/scene/number_format.h"
#include "engine/scene/scene_schema.h"
#include "tests/unit/scene_test_support.h"

using namespace chipdem;
using namespace chipdem::test;

namespace {

std::string defaultSceneFileText() {
  std::ifstream file(std::string(CHIPDEM_SOURCE_DIR) + "/share/scenes/default.toml");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void collectLeafKeys(const toml::table& table, const std::string& prefix, std::set<std::string>& keys) {
  for (auto&& [key, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (auto* sub = node.as_table()) collectLeafKeys(*sub, dotted, keys);
    else keys.insert(dotted);
  }
}

std::set<std::string> schemaKeys() {
  std::set<std::string> keys;
  for (const auto& key : sceneSchema()) keys.insert(key.key);
  return keys;
}

bool endsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

bool rejected(const std::string& assignment) {
  try {
    loadScene(fromSets({assignment}));
  } catch (const SceneError&) {
    return true;
  }
  return false;
}

bool rejectedAsOutOfRange(const std::string& key, const std::string& value) {
  try {
    loadScene(fromSets({key + "=" + value}));
  } catch (const SceneError& error) {
    return std::string(error.what()).find(key + " = " + value + " is") != std::string::npos;
  }
  return false;
}

}  // namespace

TEST(SceneSchema, EmbeddedDefaultIsTheShareFile) { EXPECT_EQ(defaultSceneFileText(), kEmbeddedDefaultScene); }

TEST(SceneSchema, DefaultTomlHasExactlyTheSchemasKeys) {
  std::set<std::string> in_file;
  collectLeafKeys(toml::parse(defaultSceneFileText()), "", in_file);
  const std::set<std::string> in_schema = schemaKeys();
  for (const auto& key : in_schema) EXPECT_TRUE(in_file.count(key)) << key << " missing from default.toml";
  for (const auto& key : in_file) EXPECT_TRUE(in_schema.count(key)) << key << " in default.toml is not in the schema";
  EXPECT_GE(in_schema.size(), 50u);
}

TEST(SceneSchema, EveryKeyInDefaultTomlHasACommentAbove) {
  std::istringstream lines(defaultSceneFileText());
  std::string line, previous;
  while (std::getline(lines, line)) {
    const bool assignment = !line.empty() && line[0] != '#' && line[0] != '[' && line.find(" = ") != std::string::npos;
    if (assignment) {
      EXPECT_EQ(previous.rfind("#", 0), 0u) << "no comment above: " << line;
    }
    if (!line.empty()) previous = line;
  }
}

TEST(SceneSchema, EmbeddedDefaultLoadsAndMatchesTheStructDefaults) {
  // Without its material preset (which replaces the bond values, test_material_presets.cpp).
  const SceneSpec loaded = loadScene(fromSets({"material=none"}));
  SceneSpec expected;
  expected.material = "none";
  std::string differing;
  for (const auto& key : differingKeys(loaded, expected)) differing += key + " ";
  EXPECT_EQ(differing, "");
}

TEST(SceneSchema, BondDefaultsAreTheT300EpoxyValues) {
  // default.toml's own bond values: the calibration's start, in force with material = "none".
  const SceneSpec spec = loadScene(fromSets({"material=none"}));
  EXPECT_EQ(spec.bonds.fibre.youngs_modulus_GPa, 230);
  EXPECT_EQ(spec.bonds.fibre.tensile_strength_MPa, 3100);
  EXPECT_EQ(spec.bonds.fibre.shear_strength_MPa, 1500);
  EXPECT_EQ(spec.bonds.matrix.youngs_modulus_GPa, 4.0);
  EXPECT_EQ(spec.bonds.matrix.tensile_strength_MPa, 90);
  EXPECT_EQ(spec.bonds.matrix.shear_strength_MPa, 80);
  EXPECT_EQ(spec.bonds.interface.youngs_modulus_GPa, 6.0);
  EXPECT_EQ(spec.bonds.interface.tensile_strength_MPa, 60);
  EXPECT_EQ(spec.bonds.interface.shear_strength_MPa, 70);
  EXPECT_EQ(spec.bonds.interface.beam_width_ratio, 1.0);
}

TEST(SceneSchema, KeysAreUniqueAndDescribed) {
  EXPECT_EQ(schemaKeys().size(), sceneSchema().size());
  for (const auto& key : sceneSchema()) {
    EXPECT_FALSE(key.description.empty()) << key.key;
    EXPECT_EQ(findSceneKey(key.key), &key);
  }
  EXPECT_EQ(findSceneKey("tool.rake_angle"), nullptr);
}

TEST(SceneSchema, EveryNumericKeyRejectsNanAndInfinity) {
  for (const auto& key : sceneSchema()) {
    if (key.type != KeyType::Double) continue;
    for (const char* value : {"nan", "inf", "-inf"}) {
      try {
        loadScene(fromSets({key.key + "=" + value}));
        ADD_FAILURE() << key.key << "=" << value << " was accepted";
      } catch (const SceneError& error) {
        EXPECT_CONTAINS(error.what(), key.key + " = " + value + " is not a finite number");
        EXPECT_CONTAINS(error.what(), key.range.describe());
      }
    }
  }
}

TEST(SceneSchema, EveryBoundIsEnforcedJustBeyondIt) {
  for (const auto& key : sceneSchema()) {
    if (key.type == KeyType::Name) continue;
    if (key.range.lower) {
      const double step = key.type == KeyType::Integer ? 1 : 1e-6 * std::max(1.0, std::abs(key.range.lower->value));
      const std::string below = formatShortest(key.range.lower->value - step);
      EXPECT_TRUE(rejectedAsOutOfRange(key.key, below)) << key.key << "=" << below;
      const std::string at = formatShortest(key.range.lower->value);
      EXPECT_EQ(rejectedAsOutOfRange(key.key, at), !key.range.lower->closed) << key.key << "=" << at;
    }
    if (key.range.upper) {
      const double step = key.type == KeyType::Integer ? 1 : 1e-6 * std::max(1.0, std::abs(key.range.upper->value));
      const std::string above = formatShortest(key.range.upper->value + step);
      EXPECT_TRUE(rejectedAsOutOfRange(key.key, above)) << key.key << "=" << above;
      const std::string at = formatShortest(key.range.upper->value);
      EXPECT_EQ(rejectedAsOutOfRange(key.key, at), !key.range.upper->closed) << key.key << "=" << at;
    }
  }
}

TEST(SceneSchema, PhysicalRangesOfNamedKeys) {
  // The ranges the physics asks for, written out independently of the schema table.
  EXPECT_FALSE(rejected("specimen.fibre_orientation_deg=0"));
  EXPECT_FALSE(rejected("specimen.fibre_orientation_deg=179.9"));
  EXPECT_TRUE(rejected("specimen.fibre_orientation_deg=180"));
  EXPECT_TRUE(rejected("specimen.fibre_orientation_deg=-1"));
  EXPECT_TRUE(rejected("specimen.fibre_volume_fraction=0"));
  EXPECT_FALSE(rejected("specimen.fibre_volume_fraction=1"));
  EXPECT_TRUE(rejected("specimen.fibre_volume_fraction=1.01"));
  EXPECT_FALSE(rejected("tool.rake_angle_deg=-45"));
  EXPECT_TRUE(rejected("tool.rake_angle_deg=-46"));
  EXPECT_FALSE(rejected("tool.rake_angle_deg=60"));
  EXPECT_TRUE(rejected("tool.rake_angle_deg=61"));
  EXPECT_TRUE(rejected("tool.clearance_angle_deg=0"));
  EXPECT_FALSE(rejected("tool.clearance_angle_deg=20"));
  EXPECT_TRUE(rejected("tool.clearance_angle_deg=46"));
  EXPECT_FALSE(rejected("tool.edge_radius_um=0"));
  EXPECT_TRUE(rejected("tool.edge_radius_um=-0.1"));
  EXPECT_FALSE(rejected("numerics.time_step_safety_factor=2"));
  EXPECT_TRUE(rejected("numerics.time_step_safety_factor=2.01"));
  EXPECT_TRUE(rejected("numerics.time_step_safety_factor=0"));
  EXPECT_FALSE(rejected("numerics.mass_scaling_factor=1"));
  EXPECT_TRUE(rejected("numerics.mass_scaling_factor=0.99"));
  EXPECT_FALSE(rejected("numerics.threads=0"));
  EXPECT_TRUE(rejected("numerics.threads=-1"));
}

TEST(SceneSchema, LengthsModuliStrengthsDensitiesAndSpeedsMustBePositive) {
  const std::set<std::string> may_be_zero = {"tool.edge_radius_um", "cut.start_gap_um", "specimen.margin_ahead_mm", "specimen.margin_behind_mm",
                                             "specimen.entry_ramp_mm",  // 0: a vertical front face
                                             "numerics.global_damping_per_us",  // a rate: 0 is "none"
                                             "output.checkpoint_interval_us"};  // 0: no checkpoints
  const std::vector<std::string> positive_units = {"_um", "_mm", "_GPa", "_MPa", "_kg_per_m3", "_m_per_s", "_us"};
  int checked = 0;
  for (const auto& key : sceneSchema()) {
    bool has_positive_unit = false;
    for (const auto& unit : positive_units) has_positive_unit = has_positive_unit || endsWith(key.key, unit);
    if (!has_positive_unit) continue;
    ++checked;
    EXPECT_TRUE(rejectedAsOutOfRange(key.key, "-1")) << key.key;
    if (!may_be_zero.count(key.key)) {
      EXPECT_TRUE(rejectedAsOutOfRange(key.key, "0")) << key.key;
    }
  }
  EXPECT_GE(checked, 25);
}

TEST(SceneSchema, LawNamesComeFromTheLawRegistry) {
  EXPECT_EQ(findSceneKey("bonds.law")->allowed_names(), bondLawNames());
  EXPECT_EQ(findSceneKey("contacts.normal_law")->allowed_names(), normalContactLawNames());
  EXPECT_EQ(findSceneKey("contacts.tangential_law")->allowed_names(), tangentialContactLawNames());
  EXPECT_EQ(findSceneKey("contacts.cohesive_law")->allowed_names(), cohesiveContactLawNames());
  EXPECT_EQ(bondLawNames(), std::vector<std::string>{"beam"});
  EXPECT_EQ(normalContactLawNames(), (std::vector<std::string>{"linear-dashpot", "hertz"}));
  EXPECT_EQ(tangentialContactLawNames(), std::vector<std::string>{"incremental-coulomb"});
  EXPECT_EQ(cohesiveContactLawNames(), std::vector<std::string>{"none"});
}

TEST(SceneSchema, TableNamesIncludeParentsOfSubTables) {
  const auto& tables = sceneTableNames();
  const std::set<std::string> names(tables.begin(), tables.end());
  EXPECT_TRUE(names.count("bonds"));
  EXPECT_TRUE(names.count("bonds.fibre"));
  EXPECT_FALSE(names.count(""));
}
