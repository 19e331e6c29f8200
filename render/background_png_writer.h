#pragma once
// Writes PNG files on other threads, while the caller renders the next frames.
// Why: encoding (zlib and libpng's filters) took 55 % of a frame's time on the default run's
// frames (perf, 1280x720), and the render loop waited for it.
#include <deque>
#include <future>
#include <string>
#include <utility>
#include <vector>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace chipdem::render {

class BackgroundPngWriter {
 public:
  // At most `in_flight` files are written at once.
  explicit BackgroundPngWriter(int in_flight);
  BackgroundPngWriter(const BackgroundPngWriter&) = delete;
  BackgroundPngWriter& operator=(const BackgroundPngWriter&) = delete;
  // Starts writing this file (the image is the writer's alone from now on), first waiting for
  // the oldest file in flight when `in_flight` are; returns that file (empty if none waited
  // for). Throws the failure of the file it waited for.
  std::string write(vtkSmartPointer<vtkImageData> image, std::string path);
  // Waits for every file in flight and returns them in the order they were given; throws the
  // first failure.
  std::vector<std::string> finish();
  // Waits for the files still in flight; their failures are not reported (finish() does).
  ~BackgroundPngWriter();

 private:
  std::string waitForOldest();
  int in_flight_;
  std::deque<std::pair<std::future<void>, std::string>> pending_;
};

}  // namespace chipdem::render
