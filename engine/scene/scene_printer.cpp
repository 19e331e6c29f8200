#include "engine/scene/scene_printer.h"

#include "engine/scene/scene_schema.h"

namespace chipdem {

namespace {

std::string commentLine(const KeyDescriptor& key) {
  return "# " + key.description + "; " + key.describeValid() + "\n";
}

std::string keyLine(const KeyDescriptor& key, const SceneSpec& spec) {
  return key.leaf() + " = " + formatKeyValue(key, spec) + "\n";
}

}  // namespace

std::string printScene(const SceneSpec& spec) {
  std::string text =
      "# chipdem scene, fully resolved (defaults, preset, scene file and --set applied).\n"
      "# Loading this file reproduces the same scene; the preset below is applied first and\n"
      "# then overridden by every key that follows.\n";
  std::string current_table;
  for (const auto& key : sceneSchema()) {
    if (key.table() != current_table) {
      current_table = key.table();
      text += "\n[" + current_table + "]\n";
    }
    text += commentLine(key) + keyLine(key, spec);
  }
  return text;
}

}  // namespace chipdem
