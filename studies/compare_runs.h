#pragma once
// `chipdem compare REF NEW`: image-diff and force regression of two runs or two studies (issue 8).
// REF and NEW are two run.h5 files, two run folders (holding run.h5) or two study folders
// (holding summary.csv and cases/<id>/run.h5; cases matched by id). Frames at matched simulated
// times are rendered with the same view, colour mode and size and compared with
// vtkImageDifference; the F_c and F_t series and steady-state means with a relative tolerance.
// Reference: docs/compare.md.
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/exit_codes.h"

namespace chipdem::studies {

// REF and NEW cannot be compared: missing input, a run against a study, different frame times or
// scene geometry. The message says what does not match.
class CompareInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The render tests' thresholded-error limit (tests/render/render_test_support.h kImageDiffThreshold).
inline constexpr double kDefaultImageThreshold = 0.5;
inline constexpr double kDefaultForceRtol = 0.02;
// Relative tolerance on the frame times of REF and NEW.
inline constexpr double kFrameTimeRtol = 1e-9;

struct CompareOptions {
  std::string out_dir;  // report.md, report.json, diff/, flipbook; created if missing
  double threshold = kDefaultImageThreshold;
  double force_rtol = kDefaultForceRtol;
  int width_px = 640;
  int height_px = 360;
  std::string color_mode = "camera";
  bool movie = true;            // flip-book of the worst run when something differs
  double fps = 5;
  std::ostream* log = nullptr;  // progress lines (null: quiet)
};

struct FrameDifference {
  int frame = 0;
  double time_s = 0;
  double error = 0;       // vtkImageDifference thresholded error
  std::string diff_png;   // DIR/diff/... side-by-side image when over the threshold, else empty
};

struct ForceDifference {
  std::string name;  // "F_c" or "F_t"
  double ref_mean_N_per_mm = 0, new_mean_N_per_mm = 0;
  double mean_rel_diff = 0;          // |new - ref| / |ref| of the steady-state means
  double series_max_abs_diff_N_per_mm = 0;
  double series_max_abs_diff_time_s = 0;
  double series_rel_diff = 0;        // max |new - ref| / max |ref| over the series
  bool pass = true;
};

struct RunComparison {
  std::string id;  // case id for studies, "run" for two runs
  std::string ref_path, new_path;
  std::string problem;  // non-empty: the case could not be compared (missing, unmatched)
  bool bad_input = false;  // the problem is unmatched input (frame times, geometry, unreadable)
  std::vector<FrameDifference> frames;  // one per matched frame
  int frames_over_threshold = 0;
  double max_image_error = 0;
  int max_image_error_frame = -1;
  double max_image_error_time_s = 0;
  ForceDifference F_c, F_t;
  bool images_pass = true;
  bool pass() const { return problem.empty() && images_pass && F_c.pass && F_t.pass; }
};

struct CompareReport {
  std::string kind;  // "run" or "study"
  std::string ref, new_;
  double threshold = 0, force_rtol = 0;
  std::string color_mode;
  int width_px = 0, height_px = 0;
  std::vector<RunComparison> runs;
  std::vector<std::string> only_in_ref, only_in_new;  // study cases present on one side only
  std::string movie;  // flip-book file, empty when none was made
  bool pass() const;
  bool badInput() const;  // a case could not be compared (unmatched frames or geometry)
  const RunComparison* worst() const;
};

// "run" or "study" for a path; throws CompareInputError for a missing path or anything else.
std::string classifyCompareInput(const std::string& path, const char* role);

// Compares two runs: throws CompareInputError when they cannot be matched.
RunComparison compareRunFiles(const std::string& id, const std::string& ref_h5, const std::string& new_h5,
                              const CompareOptions& options);

// Whole comparison: runs or studies, the side-by-side images and the flip-book (not the report).
// Throws CompareInputError for bad input at the top level (missing, run vs study, unmatched runs).
CompareReport compare(const std::string& ref, const std::string& new_, const CompareOptions& options);

void writeCompareReportMarkdown(const CompareReport& report, const std::string& path);
void writeCompareReportJson(const CompareReport& report, const std::string& path);

// The command: ok everything within tolerance, differs, bad input, or cannot write (cli/exit_codes.h).
ExitCode compareCommand(const std::string& ref, const std::string& new_, const CompareOptions& options,
                        std::ostream& out, std::ostream& err);

}  // namespace chipdem::studies
