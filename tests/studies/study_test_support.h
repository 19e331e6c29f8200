#pragma once
// Helpers of the study tests: parse a study text, its case ids, the error it gives; a file's text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "studies/study_cases.h"
#include "studies/study_definition.h"
#include "studies/study_runner.h"

namespace chipdem::studies::testing_support {

inline StudyDefinition parse(const std::string& text) { return parseStudy(text, "study.toml", CHIPDEM_SOURCE_DIR); }

inline std::vector<std::string> idsOf(const std::string& text) {
  std::vector<std::string> ids;
  for (const StudyCase& c : expandCases(parse(text))) ids.push_back(c.id);
  return ids;
}

// The message of the StudyError that parsing (and loading every case) throws.
inline std::string errorOf(const std::string& text) {
  try {
    expandCases(parse(text));
  } catch (const StudyError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

// A study's output folder under the tests' scratch folder, emptied.
inline std::string freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(CHIPDEM_STUDY_TEST_OUT) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Running `study` into `out` with the real executable, two cases at a time.
inline StudyRunOptions studyOptions(const std::string& study, const std::string& out, std::ostream* err) {
  StudyRunOptions o;
  o.study_file = study;
  o.out_dir = out;
  o.jobs = 2;
  o.executable = CHIPDEM_EXECUTABLE;
  o.err = err;
  return o;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// One error path of a parameterised test: an input and the parts its message must hold.
struct ErrorCase {
  const char* what;
  std::string text;
  std::vector<const char*> expected;  // substrings of the message
};

inline std::string errorCaseName(const ::testing::TestParamInfo<ErrorCase>& info) { return info.param.what; }
// gtest prints the parameter in the test's listing: its name, not its bytes.
inline void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.what; }

inline void expectParts(const std::string& message, const std::vector<const char*>& parts) {
  for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

}  // namespace chipdem::studies::testing_support
