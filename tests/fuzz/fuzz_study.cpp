// libFuzzer target: study files. Any input must parse or raise a StudyError / SceneError
// (user errors with a message); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/scene/scene_error.h"
#include "studies/study_definition.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    chipdem::studies::parseStudy(text, "fuzz-study.toml", "/nonexistent-dir");
  } catch (const chipdem::studies::StudyError&) {
  } catch (const chipdem::SceneError&) {
  }
  return 0;
}
