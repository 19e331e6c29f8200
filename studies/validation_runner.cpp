#include "studies/validation_runner.h"

#include <filesystem>
#include <ostream>

#include "engine/io/hdf5_handles.h"
#include "studies/null_stream.h"

namespace chipdem::studies {

namespace {

namespace fs = std::filesystem;

StudyRunOptions studyOptions(const ValidationRunOptions& o) {
  StudyRunOptions s;
  s.out_dir = o.out_dir;
  s.jobs = o.jobs;
  s.retry_failed = o.retry_failed;
  s.executable = o.executable;
  s.progress = o.progress;
  s.stop = o.stop;
  s.out = o.out;
  s.err = o.err;
  s.command_name = "validate";
  return s;
}

std::vector<std::string> sharedKeys(const StudyDefinition& study) {
  std::vector<std::string> keys;
  for (const StudyOverride& o : study.overrides) keys.push_back(o.key->key + " = " + describeSceneValue(o.value.value));
  return keys;
}

void printVerdict(const ValidationReport& report, const std::string& out_dir, std::ostream& out) {
  for (const CriterionResult& criterion : report.criteria) {
    std::size_t passed = 0;
    for (const CriterionCheck& check : criterion.checks) passed += check.pass;
    out << criterion.name << ": " << (criterion.pass() ? "holds" : "FAILS") << " (" << passed << " of "
        << criterion.checks.size() << " checks pass)\n";
  }
  out << (report.pass() ? "PASS" : "FAIL") << ": " << (fs::path(out_dir) / "report.md").string() << ", report.json\n";
}

ExitCode writeReport(const ValidationSet& set, const PreparedStudy& study, const ValidationRunOptions& o) {
  const ValidationReport report = validationReport(set, study, o.out_dir);
  try {
    writeValidationMarkdown(report, (fs::path(o.out_dir) / "report.md").string());
    writeValidationJson(report, (fs::path(o.out_dir) / "report.json").string());
  } catch (const h5::IoError& error) {
    orNullStream(o.err) << "chipdem validate: " << error.what() << "\n";
    return kExitIoError;
  }
  printVerdict(report, o.out_dir, orNullStream(o.out));
  return report.pass() ? kExitOk : kExitCriteriaFailed;
}

}  // namespace

ValidationReport validationReport(const ValidationSet& set, const PreparedStudy& study, const std::string& out_dir) {
  ValidationReport report;
  report.validation_set = set.study.origin;
  report.roles = ValidationRoles{set.preset, set.reference_preset};
  report.shared_keys = sharedKeys(set.study);
  report.compared_with_measured = study.measured.has_value();
  const StudySummary summary = summarizeStudy(study, out_dir);
  for (std::size_t i = 0; i < study.cases.size(); ++i)
    report.cases.push_back(measureCase(out_dir, study.cases[i], summary.rows[i], report.definitions));
  report.criteria = evaluateCriteria(report.cases, report.roles, report.limits);
  return report;
}

ExitCode listValidationCases(const ValidationSetOptions& options, std::ostream& out, std::ostream& err) {
  try {
    for (const StudyCase& c : expandCases(loadValidationSet(options).study)) out << c.id << "\n";
    return kExitOk;
  } catch (const StudyError& error) {
    err << "chipdem validate: " << error.what() << "\n";
    return kExitBadInput;
  }
}

ExitCode runValidation(const ValidationRunOptions& o) {
  ValidationSet set;
  PreparedStudy study;
  try {
    if (o.out_dir.empty()) throw StudyError("--out DIR is required (the validation's output folder)");
    set = loadValidationSet(o.set);
    study = prepareStudy(set.study, o.measured_file);
  } catch (const StudyError& error) {
    orNullStream(o.err) << "chipdem validate: " << error.what() << "\n";
    return kExitBadInput;
  }
  const ExitCode cases = runPreparedStudy(study, studyOptions(o));
  if (cases == kExitOk || cases == kExitCasesFailed) return writeReport(set, study, o);  // a failed case fails `stable`
  return cases;
}

}  // namespace chipdem::studies
