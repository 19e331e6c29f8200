#pragma once
// The study's live progress line on a terminal: cases done, running, failed, and an ETA from the
// durations of the cases finished so far. Silent when not on a terminal.
#include <chrono>
#include <iosfwd>
#include <string>

namespace chipdem::studies {

class StudyProgress {
 public:
  // `label` starts the line ("study", "validate").
  StudyProgress(std::ostream* terminal, int total, int already_done, int parallel, std::string label = "study");
  void started();
  void finished(bool failed, double wall_s);
  void draw();    // redraws the line (at most a few times a second)
  void finish();  // ends the line
  // "3/12 done, 2 running, 1 failed, ETA 1m20s"
  std::string line() const;

 private:
  std::ostream* terminal_;
  std::string label_;
  int total_, done_, running_ = 0, failed_ = 0, parallel_, finished_here_ = 0;
  double finished_seconds_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
  std::chrono::steady_clock::time_point last_finish_ = std::chrono::steady_clock::now();
};

// "45s", "3m05s", "1h02m".
std::string formatDuration(double seconds);

}  // namespace chipdem::studies
