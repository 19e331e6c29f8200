#pragma once
// Helpers for the scene tests: scene files on disk, and the message of an expected SceneError.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "engine/scene/scene_error.h"
#include "engine/scene/scene_loader.h"

// gtest's own substring predicates (the tests link gtest, not gmock).
#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::testing::IsSubstring, part, text)
#define EXPECT_NOT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::testing::IsNotSubstring, part, text)

namespace chipdem::test {

// A scene file written under the test temp dir, removed again at the end of the test.
class TempSceneFile {
 public:
  TempSceneFile(const std::string& name, const std::string& text)
      : path_(::testing::TempDir() + "chipdem_" + uniquePrefix() + name) {
    std::ofstream(path_) << text;
  }
  ~TempSceneFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static std::string uniquePrefix() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return std::string(info->test_suite_name()) + "_" + info->name() + "_";
  }
  std::string path_;
};

inline SceneSources fromFile(const std::string& path, std::vector<std::string> overrides = {}) {
  SceneSources sources;
  sources.scene_file = path;
  sources.overrides = std::move(overrides);
  return sources;
}

inline SceneSources fromSets(std::vector<std::string> overrides) {
  SceneSources sources;
  sources.overrides = std::move(overrides);
  return sources;
}

// The message of the SceneError that loading `sources` throws; "" (and a test failure) if none.
inline std::string loadError(const SceneSources& sources) {
  try {
    loadScene(sources);
  } catch (const SceneError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a SceneError";
  return "";
}

inline std::string loadFileError(const std::string& name, const std::string& text,
                                 std::vector<std::string> overrides = {}) {
  TempSceneFile file(name, text);
  return loadError(fromFile(file.path(), std::move(overrides)));
}

}  // namespace chipdem::test
