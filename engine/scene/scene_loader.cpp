#include "engine/scene/scene_loader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "embedded_default_scene.h"
#include "engine/scene/key_suggestion.h"
#include "engine/scene/material_presets.h"
#include "engine/scene/number_format.h"
#include "engine/scene/presets.h"
#include "engine/scene/scene_toml_reader.h"
#include "engine/scene/scene_validation.h"
#include "engine/scene/set_override.h"

namespace chipdem {

namespace {

std::string readSceneFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError(SourceLocation{path, 0, 0}, std::string("cannot read scene file: ") + std::strerror(errno));
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::optional<toml::table> userSceneTable(const SceneSources& sources) {
  if (sources.scene_text) return parseSceneToml(*sources.scene_text, sources.scene_file.value_or("<scene>"));
  if (sources.scene_file) return parseSceneToml(readSceneFile(*sources.scene_file), *sources.scene_file);
  return std::nullopt;
}

std::vector<SetOverride> parseOverrides(const std::vector<std::string>& texts) {
  std::vector<SetOverride> overrides;
  for (const auto& text : texts) overrides.push_back(parseSetOverride(text));
  return overrides;
}

std::optional<NamedPreset> presetSetBy(const std::vector<SetOverride>& overrides) {
  std::optional<NamedPreset> chosen;
  for (const auto& override_ : overrides) {
    if (override_.key->key != "preset") continue;
    if (auto* name = std::get_if<std::string>(&override_.value)) chosen = NamedPreset{*name, override_.where};
  }
  return chosen;
}

NamedPreset choosePreset(const SceneSources& sources, const std::vector<SetOverride>& overrides,
                         const std::optional<toml::table>& user_table, const toml::table& default_table) {
  if (sources.preset) return NamedPreset{*sources.preset, SourceLocation{"--preset", 0, 0}};
  if (auto from_set = presetSetBy(overrides)) return *from_set;
  if (user_table) {
    if (auto from_file = presetNamedIn(*user_table)) return *from_file;
  }
  if (auto from_default = presetNamedIn(default_table)) return *from_default;
  return NamedPreset{"default", SourceLocation{kEmbeddedDefaultSceneOrigin, 0, 0}};
}

const PresetDefinition& knownPreset(const NamedPreset& chosen) {
  if (const PresetDefinition* preset = findPreset(chosen.name)) return *preset;
  std::string message = "unknown preset \"" + chosen.name + "\"";
  if (auto suggestion = closestName(chosen.name, presetNames())) message += " (did you mean \"" + *suggestion + "\"?)";
  message += "; known presets:";
  for (const auto& name : presetNames()) message += " " + name;
  throw SceneError(chosen.where, message);
}

// The embedded default must set every key: it is the single source of default values.
void requireEveryKeySet(const KeyOrigins& origins) {
  for (const auto& key : sceneSchema()) {
    if (!origins.count(key.key))
      throw SceneError(SourceLocation{kEmbeddedDefaultSceneOrigin, 0, 0},
                       "internal error: the default scene does not set '" + key.key + "'");
  }
}

std::string materialPresetOrigin(const std::string& material, double disc_diameter_um) {
  return "material preset " + materialPresetFileName(material, disc_diameter_um) + " (embedded)";
}

// The preset text of `material` at this disc diameter, or a SceneError naming both keys, where
// they were set, and the diameters that have a preset.
const char* materialPresetText(const std::string& material, double disc_diameter_um, const KeyOrigins& origins) {
  if (const char* text = findMaterialPreset(material, disc_diameter_um)) return text;
  const KeyOrigin& where = origins.at("material");
  std::string message = "material = \"" + material + "\": no preset for specimen.disc_diameter_um = " +
                        formatShortest(disc_diameter_um) + " (set at " +
                        describeLocation(origins.at("specimen.disc_diameter_um").where) +
                        "); presets exist for disc_diameter_um =";
  const std::vector<double> known = materialPresetResolutions(material);
  for (std::size_t k = 0; k < known.size(); ++k) message += (k ? ", " : " ") + formatShortest(known[k]);
  message += " (share/materials/); use one of those, run `chipdem calibrate --resolution-um " +
             formatShortest(disc_diameter_um) + "`, or set material = \"none\" to use the [bonds] keys as they stand";
  throw SceneError(where.where, message);
}

void applyPreset(const PresetDefinition& preset, SceneSpec& spec, KeyOrigins& origins) {
  applySceneTable(parseSceneToml(preset.toml_text, std::string("preset '") + preset.name + "'"), spec, origins);
}

// The embedded default, parsed once (a study loads every case's scene, the fuzzer millions).
const toml::table& embeddedDefaultTable() {
  static const toml::table table = parseSceneToml(kEmbeddedDefaultScene, kEmbeddedDefaultSceneOrigin);
  return table;
}

}  // namespace

LoadedScene loadSceneWithOrigins(const SceneSources& sources) {
  // The user's layers first: their syntax errors need nothing else.
  const std::optional<toml::table> user_table = userSceneTable(sources);
  const std::vector<SetOverride> overrides = parseOverrides(sources.overrides);
  const toml::table& default_table = embeddedDefaultTable();
  const NamedPreset chosen = choosePreset(sources, overrides, user_table, default_table);
  const PresetDefinition& preset = knownPreset(chosen);

  // Layers in order; the material preset (when one is named) goes after the resolution preset.
  auto assemble = [&](const toml::table* material) {
    LoadedScene scene;
    applySceneTable(default_table, scene.spec, scene.origins);
    requireEveryKeySet(scene.origins);
    applyPreset(preset, scene.spec, scene.origins);
    if (material) applySceneTable(*material, scene.spec, scene.origins);
    if (user_table) applySceneTable(*user_table, scene.spec, scene.origins);
    for (const auto& override_ : overrides) {
      assignSceneValue(*override_.key, override_.value, override_.where, scene.spec, scene.origins);
    }
    // The preset keys of the sources only chose the preset; record the one that was applied.
    assignSceneValue(*findSceneKey("preset"), SceneValue{chosen.name}, chosen.where, scene.spec, scene.origins);
    return scene;
  };
  // First pass: which material, at which disc diameter; the second applies its preset under
  // the scene's own keys, so a scene file or --set still overrides any bond value.
  LoadedScene scene = assemble(nullptr);
  if (scene.spec.material != "none") {
    const std::string origin = materialPresetOrigin(scene.spec.material, scene.spec.specimen.disc_diameter_um);
    const toml::table material =
        parseSceneToml(materialPresetText(scene.spec.material, scene.spec.specimen.disc_diameter_um, scene.origins), origin);
    scene = assemble(&material);
  }
  checkSceneConsistency(scene.spec, &scene.origins);
  return scene;
}

SceneSpec loadScene(const SceneSources& sources) { return loadSceneWithOrigins(sources).spec; }

}  // namespace chipdem
