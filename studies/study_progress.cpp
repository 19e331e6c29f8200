#include "studies/study_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <utility>

namespace chipdem::studies {

StudyProgress::StudyProgress(std::ostream* terminal, int total, int already_done, int parallel, std::string label)
    : terminal_(terminal), label_(std::move(label)), total_(total), done_(already_done), parallel_(std::max(1, parallel)) {}

void StudyProgress::started() { ++running_; }

void StudyProgress::finished(bool failed, double wall_s) {
  --running_;
  ++done_;
  failed_ += failed;
  ++finished_here_;
  finished_seconds_ += wall_s;
  last_finish_ = std::chrono::steady_clock::now();
  last_draw_ = {};
  draw();
}

std::string StudyProgress::line() const {
  std::string text = std::to_string(done_) + "/" + std::to_string(total_) + " done, " + std::to_string(running_) +
                     " running, " + std::to_string(failed_) + " failed";
  if (finished_here_ > 0 && done_ < total_) {
    const double mean = finished_seconds_ / finished_here_;
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_finish_).count();
    text += ", ETA " + formatDuration(mean * std::ceil(double(total_ - done_) / parallel_) - since);
  }
  return text;
}

void StudyProgress::draw() {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(500)) return;
  last_draw_ = now;
  *terminal_ << "\r\033[K" << label_ << ": " << line() << std::flush;
}

void StudyProgress::finish() {
  if (!terminal_) return;
  *terminal_ << "\n";  // finished() drew the last state
}

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s < 60) std::snprintf(text, sizeof text, "%lds", s);
  else if (s < 3600) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return text;
}

}  // namespace chipdem::studies
