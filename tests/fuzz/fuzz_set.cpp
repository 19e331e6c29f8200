// libFuzzer target: `--set KEY=VALUE` texts, one a line, as `chipdem run`, `study` and
// `validate` take them. Each must parse or raise a SceneError; the parsed ones are loaded over
// the embedded default scene (range and consistency checks) and applied to the smoke study (as
// `chipdem study --set` does), raising SceneError or StudyError at most. Anything else (crash,
// other exception, sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "embedded_smoke_study.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/set_override.h"
#include "studies/study_command_line.h"
#include "studies/study_definition.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> lines;
  for (std::size_t at = 0; at <= input.size() && lines.size() < 16;) {
    const std::size_t end = input.find('\n', at);
    lines.push_back(input.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  bool all_parse = true;
  for (const std::string& line : lines) {
    try {
      chipdem::parseSetOverride(line);
    } catch (const chipdem::SceneError&) {
      all_parse = false;
    }
  }
  if (!all_parse) return 0;
  try {
    chipdem::SceneSources src;
    src.overrides = lines;
    chipdem::loadScene(src);
  } catch (const chipdem::SceneError&) {
  }
  static const chipdem::studies::StudyDefinition smoke =
      chipdem::studies::parseStudy(chipdem::kEmbeddedSmokeStudy, "smoke.toml", "/nonexistent-dir");
  chipdem::studies::StudyDefinition study = smoke;
  try {
    chipdem::studies::applyCommandLineOverrides(study, lines);
  } catch (const chipdem::studies::StudyError&) {
  } catch (const chipdem::SceneError&) {
  }
  return 0;
}
