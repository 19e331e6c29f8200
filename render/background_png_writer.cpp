#include "render/background_png_writer.h"

#include <algorithm>

#include "render/frame_renderer.h"

namespace chipdem::render {

BackgroundPngWriter::BackgroundPngWriter(int in_flight) : in_flight_(std::max(1, in_flight)) {}

std::string BackgroundPngWriter::write(vtkSmartPointer<vtkImageData> image, std::string path) {
  std::string done;
  if (static_cast<int>(pending_.size()) >= in_flight_) done = waitForOldest();
  auto job = std::async(std::launch::async, [image = std::move(image), path]() { writePng(image, path); });
  pending_.emplace_back(std::move(job), std::move(path));
  return done;
}

std::string BackgroundPngWriter::waitForOldest() {
  auto [job, path] = std::move(pending_.front());
  pending_.pop_front();
  job.get();  // rethrows the writer's failure
  return path;
}

std::vector<std::string> BackgroundPngWriter::finish() {
  std::vector<std::string> done;
  while (!pending_.empty()) done.push_back(waitForOldest());
  return done;
}

BackgroundPngWriter::~BackgroundPngWriter() {
  for (auto& [job, path] : pending_) job.wait();
}

}  // namespace chipdem::render
