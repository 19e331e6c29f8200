// libFuzzer target: scene text and --set overrides. Any input must either load or raise a
// SceneError (a user error with a message); anything else (crash, other exception, sanitizer
// report) is a bug. Input layout: the scene text, then optionally "\n#--set\n" and one
// override per line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  chipdem::SceneSources src;
  const std::size_t split = input.find("\n#--set\n");
  src.scene_file = "fuzz.toml";
  src.scene_text = input.substr(0, split);
  if (split != std::string::npos) {
    std::size_t at = split + 8;
    while (at <= input.size()) {
      const std::size_t end = input.find('\n', at);
      src.overrides.push_back(input.substr(at, end == std::string::npos ? std::string::npos : end - at));
      if (end == std::string::npos) break;
      at = end + 1;
    }
  }
  try {
    const chipdem::SceneSpec spec = chipdem::loadScene(src);
    // A loaded scene prints to a text that loads back to the same scene.
    chipdem::SceneSources again;
    again.scene_file = "printed.toml";
    again.scene_text = chipdem::printScene(spec);
    if (chipdem::printScene(chipdem::loadScene(again)) != *again.scene_text) __builtin_trap();
  } catch (const chipdem::SceneError&) {
  }
  return 0;
}
