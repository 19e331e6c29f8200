// --beside: the user's camera frames read (folder or movie), checked, paired at equal cut length
// and placed beside the simulated frames at the same scale; the montage against its baseline.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkImageData.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/exit_codes.h"
#include "render/beside.h"
#include "render/frame_renderer.h"
#include "render/image_compose.h"
#include "render/movie_writer.h"
#include "render/render_run.h"
#include "render_test_support.h"

namespace chipdem::render {
namespace {

namespace fs = std::filesystem;
using testing::outputDir;
using testing::testScene;

constexpr int kW = 480, kH = 270;

// A stand-in for a camera frame (grey levels only, as such cameras give): bright fibre strands
// at 45 deg on a darker matrix, a dark crack, a black tool corner; 400 x 300 pixels.
vtkSmartPointer<vtkImageData> fakeCameraFrame(int k) {
  auto img = blankRgb(400, 300, 0);
  auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) {
      const double across = (x + k * 3 - y) / std::sqrt(2.0);
      double g = std::fmod(std::fabs(across), 9.0) < 4.0 ? 190 : 90;
      if (y > 200) g = 20;                                       // air above the workpiece
      if (std::fabs(x - 0.8 * y - 40) < 2 && y < 150) g = 10;    // a crack
      if (x > 260 + k * 2 && y > 120) g = 60;                    // the tool
      unsigned char* q = p + (static_cast<std::size_t>(y) * 400 + static_cast<std::size_t>(x)) * 3;
      q[0] = q[1] = q[2] = static_cast<unsigned char>(g);
    }
  return img;
}

std::string cameraFolder(const std::string& name, int frames) {
  const std::string d = outputDir() + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < frames; ++k) {
    char file[64];
    std::snprintf(file, sizeof file, "/cam_%03d.png", k);
    writePng(fakeCameraFrame(k), d + file);
  }
  return d;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const RenderInputError& e) {
    return e.what();
  }
  return "";
}

TEST(Beside, MontageMatchesBaseline) {
  RenderOptions o;
  o.width_px = kW;
  o.height_px = kH;
  FrameRenderer r(o);
  r.setBonds(&testScene().bonds);
  auto sim = r.render(testScene().run, testScene().frame);
  const double umPerPx = r.lastView().width_um / kW;
  // The camera frame at 0.8 um a pixel: drawn larger than the simulation's ~0.67 um a pixel.
  auto pair = composeBeside(sim, umPerPx, fakeCameraFrame(0), 0.8, 50, "camera: cam_000.png");
  ASSERT_EQ(pair->GetDimensions()[0], 2 * kW);
  ASSERT_EQ(pair->GetDimensions()[1], kH);
  auto cmp = testing::compareWithBaseline(pair, "montage_beside");
  EXPECT_TRUE(cmp.same) << cmp.message;
}

TEST(Beside, FramesAreCheckedBeforeUse) {
  EXPECT_NE(errorOf([] { CameraFrames("/no/such/folder", "/tmp"); }).find("no such file or folder"), std::string::npos);
  const std::string empty = cameraFolder("beside_empty", 0);
  EXPECT_NE(errorOf([&] { CameraFrames(empty, "/tmp"); }).find("holds no .png frames"), std::string::npos);
  const std::string bad = cameraFolder("beside_bad", 2);
  std::ofstream(bad + "/cam_002.png") << "not a png";
  EXPECT_NE(errorOf([&] { CameraFrames(bad, "/tmp"); }).find("cam_002.png is not a readable PNG"), std::string::npos);
  const std::string sizes = cameraFolder("beside_sizes", 1);
  writePng(blankRgb(10, 10, 0), sizes + "/cam_001.png");
  EXPECT_NE(errorOf([&] { CameraFrames(sizes, "/tmp"); }).find("give frames of one size"), std::string::npos);
  const CameraFrames ok(cameraFolder("beside_ok", 3), "/tmp");
  EXPECT_EQ(ok.size(), 3u);
  EXPECT_EQ(ok.width(), 400);
  EXPECT_EQ(ok.read(2)->GetDimensions()[1], 300);
}

TEST(Beside, PairsAtEqualCutLength) {
  BesideOptions o;
  o.um_per_px = 1;
  // In order: the counts must agree.
  EXPECT_EQ(matchCameraFrames({1e-6, 2e-6}, 2, o, 1.0), (std::vector<std::size_t>{0, 1}));
  EXPECT_NE(errorOf([&] { matchCameraFrames({1e-6, 2e-6, 3e-6}, 2, o, 1.0); }).find("counts must be equal"),
            std::string::npos);
  // 100,000 frames/s at 1 m/s: 10 um of cut a frame, from 50 um on.
  o.frame_rate_per_s = 1e5;
  o.first_cut_um = 50;
  EXPECT_EQ(matchCameraFrames({50e-6, 71e-6, 89e-6}, 5, o, 1.0), (std::vector<std::size_t>{0, 2, 4}));
  o.cutting_speed_m_per_s = 2.0;  // the experiment's speed, not the run's
  EXPECT_EQ(matchCameraFrames({50e-6, 70e-6}, 5, o, 1.0), (std::vector<std::size_t>{0, 1}));
  const std::string span = errorOf([&] { matchCameraFrames({50e-6, 200e-6}, 5, o, 1.0); });
  EXPECT_NE(span.find("span"), std::string::npos) << span;
  EXPECT_NE(span.find("--beside-fps"), std::string::npos) << span;
  BesideOptions none;
  none.source = "x";
  EXPECT_NE(errorOf([&] { validateBesideOptions(none); }).find("--beside-scale UM_PER_PX"), std::string::npos);
  BesideOptions noSource;
  noSource.frame_rate_per_s = 1000;
  EXPECT_NE(errorOf([&] { validateBesideOptions(noSource); }).find("need --beside DIR_OR_MOVIE"), std::string::npos);
}

struct Result {
  int code;
  std::string out, err;
};

TEST(Beside, CommandWritesThePairsAndNamesBadInput) {
  const std::string run = outputDir() + "/beside_run." + std::to_string(::getpid()) + ".h5";
  testing::RemoveAtExit cleanup{run};
  testing::writeRunFile(run, testScene(), 3);
  RenderRunOptions o;
  o.out_dir = outputDir() + "/beside_cmd";
  fs::remove_all(o.out_dir);
  o.render.width_px = 160;
  o.render.height_px = 90;
  o.beside.source = cameraFolder("beside_cmd_frames", 3);
  o.beside.um_per_px = 1.5;
  auto go = [&] {
    std::ostringstream out, err;
    const int code = renderCommand(run, o, out, err);
    return Result{code, out.str(), err.str()};
  };
  Result r = go();
  ASSERT_EQ(r.code, kExitOk) << r.err;
  ASSERT_TRUE(fs::exists(o.out_dir + "/frame_000002.png"));
  // Mismatched counts, missing scale, no such source: exit 2 before any frame, saying what to give.
  o.out_dir = outputDir() + "/beside_cmd_bad";
  fs::remove_all(o.out_dir);
  o.beside.source = cameraFolder("beside_cmd_two", 2);
  r = go();
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("2 camera frame(s) for 3 simulated frame(s)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o.out_dir + "/frame_000000.png"));
  o.beside.um_per_px = 0;
  r = go();
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("--beside-scale"), std::string::npos) << r.err;
  o.beside.um_per_px = 1;
  o.beside.source = "/no/such/movie.mp4";
  r = go();
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("no such file or folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace chipdem::render

namespace chipdem::render {
namespace {

TEST(Beside, MovieIsDecodedByFfmpeg) {
  if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg on PATH";
  const std::string frames = cameraFolder("beside_movie_frames", 3);
  const std::string movie = outputDir() + "/beside_movie.mp4";
  std::vector<std::string> files;
  for (int k = 0; k < 3; ++k) files.push_back(frames + "/cam_00" + std::to_string(k) + ".png");
  writeMovie(files, movie, 25);
  const std::string work = outputDir() + "/beside_movie_decoded";
  fs::remove_all(work);
  const CameraFrames decoded(movie, work);
  EXPECT_EQ(decoded.size(), 3u);
  EXPECT_EQ(decoded.width(), 400);
  EXPECT_EQ(decoded.height(), 300);
  std::ofstream(outputDir() + "/beside_not_a_movie.mp4") << "garbage";
  EXPECT_NE(errorOf([&] { CameraFrames(outputDir() + "/beside_not_a_movie.mp4", work + "2"); }).find("ffmpeg could not decode"),
            std::string::npos);
}

}  // namespace
}  // namespace chipdem::render
