// BackgroundPngWriter: files written on other threads, reported in the order given, with the
// pixels given, and a failure reported by the call that waits for it.
#include "render/background_png_writer.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render_test_support.h"

namespace chipdem::render {
namespace {

namespace fs = std::filesystem;

// A w x h RGB image whose pixels depend on `seed`, so each file differs from the others.
vtkSmartPointer<vtkImageData> patternImage(int w, int h, int seed) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(w, h, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int k = 0; k < w * h * 3; ++k) p[k] = static_cast<unsigned char>((k * 7 + seed * 31) % 251);
  return img;
}

std::vector<unsigned char> pixelsOf(vtkImageData* img) {
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  int dims[3];
  img->GetDimensions(dims);
  return {p, p + dims[0] * dims[1] * 3};
}

std::vector<unsigned char> pixelsOfFile(const std::string& path) {
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return pixelsOf(reader->GetOutput());
}

std::string freshDir(const std::string& name) {
  const fs::path dir = fs::path(testing::outputDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(BackgroundPngWriter, EveryFileHasItsPixelsAndComesBackInTheOrderGiven) {
  const std::string dir = freshDir("background_writer_order");
  std::vector<std::string> given, returned;
  {
    BackgroundPngWriter writer(3);
    for (int k = 0; k < 7; ++k) {
      given.push_back(dir + "/f" + std::to_string(k) + ".png");
      const std::string done = writer.write(patternImage(64 + 8 * k, 48, k), given.back());
      if (!done.empty()) returned.push_back(done);
    }
    for (const std::string& f : writer.finish()) returned.push_back(f);
    EXPECT_TRUE(writer.finish().empty());  // nothing left in flight
  }
  EXPECT_EQ(returned, given);
  for (int k = 0; k < 7; ++k)
    EXPECT_EQ(pixelsOfFile(given[k]), pixelsOf(patternImage(64 + 8 * k, 48, k))) << given[k];
}

TEST(BackgroundPngWriter, OneWriterWaitsForEachFileBeforeTheNext) {
  const std::string dir = freshDir("background_writer_one");
  BackgroundPngWriter writer(1);
  EXPECT_EQ(writer.write(patternImage(32, 32, 1), dir + "/a.png"), "");
  EXPECT_EQ(writer.write(patternImage(32, 32, 2), dir + "/b.png"), dir + "/a.png");
  EXPECT_TRUE(fs::exists(dir + "/a.png"));
  EXPECT_EQ(writer.finish(), std::vector<std::string>{dir + "/b.png"});
}

TEST(BackgroundPngWriter, AFailedFileIsThrownByTheCallThatWaitsForItNamingThePath) {
  const std::string dir = freshDir("background_writer_failure");
  const std::string bad = dir + "/no_such_folder/f.png";
  BackgroundPngWriter writer(2);
  EXPECT_EQ(writer.write(patternImage(32, 32, 1), bad), "");  // in flight: nothing thrown yet
  writer.write(patternImage(32, 32, 2), dir + "/good.png");
  try {
    writer.finish();
    FAIL() << "the failed file was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(BackgroundPngWriter, DestructionWithAFailureInFlightWaitsAndDoesNotThrow) {
  const std::string dir = freshDir("background_writer_destroy");
  {
    BackgroundPngWriter writer(2);
    writer.write(patternImage(32, 32, 1), dir + "/missing/f.png");
    writer.write(patternImage(32, 32, 2), dir + "/g.png");
  }  // the destructor waits for both
  EXPECT_TRUE(fs::exists(dir + "/g.png"));
}

}  // namespace
}  // namespace chipdem::render
