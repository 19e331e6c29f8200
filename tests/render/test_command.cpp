// The render/plot command behaviours, called in-process: good paths and every bad input
// (clear message, exit code 2, no partial movie).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/exit_codes.h"
#include "render/movie_writer.h"
#include "render/render_run.h"
#include "render_test_support.h"

namespace chipdem::render {
namespace {

namespace fs = std::filesystem;
using testing::outputDir;

const std::string& runFile() {
  static const std::string p = [] {
    std::string path = outputDir() + "/cmd_run." + std::to_string(::getpid()) + ".h5";
    static testing::RemoveAtExit cleanup{path};
    testing::writeRunFile(path, testing::testScene(), 3);
    return path;
  }();
  return p;
}

RenderRunOptions smallOptions(const std::string& out) {
  RenderRunOptions o;
  o.out_dir = out;
  o.render.width_px = 160;
  o.render.height_px = 90;
  return o;
}

struct Result {
  int code;
  std::string out, err;
};
Result run(const std::string& file, const RenderRunOptions& o) {
  std::ostringstream out, err;
  int code = renderCommand(file, o, out, err);
  return {code, out.str(), err.str()};
}

std::string freshDir(const std::string& name) {
  const std::string d = outputDir() + "/" + name;
  fs::remove_all(d);
  return d;
}

TEST(RenderCommand, RendersSelectedFramesAndOgvMovie) {
  const std::string d = freshDir("cmd_ok");
  auto o = smallOptions(d);
  o.frames = "0:2:2";
  o.movie_path = d + "/movie.ogv";
  fs::create_directories(d);
  Result r = run(runFile(), o);
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_TRUE(fs::exists(d + "/frame_000000.png"));
  EXPECT_FALSE(fs::exists(d + "/frame_000001.png"));
  EXPECT_TRUE(fs::exists(d + "/frame_000002.png"));
  ASSERT_TRUE(fs::exists(d + "/movie.ogv"));
  EXPECT_GT(fs::file_size(d + "/movie.ogv"), 100u);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

// A log that asks the render to stop once it has listed `after` files (as Ctrl-C would).
TEST(RenderCommand, AStopRequestEndsWithWholeListedFramesAndNoMovie) {
  const std::string file = outputDir() + "/cmd_stop." + std::to_string(::getpid()) + ".h5";
  testing::RemoveAtExit cleanup{file};
  testing::writeRunFile(file, testing::testScene(), 12);
  const std::string d = freshDir("cmd_stop");
  auto o = smallOptions(d);
  o.movie_path = d + "/movie.ogv";
  std::atomic<bool> stop{false};
  o.frame_written = [&stop](const std::string&) { stop.store(true); };  // after the first frame
  o.stop_requested = &stop;
  Result r = run(file, o);
  EXPECT_EQ(r.code, kExitInterrupted) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 12 frame(s)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/movie.ogv"));
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
    if (e.path().extension() == ".png") {
      ++pngs;
      EXPECT_GT(fs::file_size(e.path()), 100u) << name;
    }
  }
  EXPECT_GE(pngs, 1);
  EXPECT_LT(pngs, 12);  // stopped: the frames after the request were not begun
  EXPECT_NE(r.err.find(std::to_string(pngs) + " of 12"), std::string::npos) << r.err;
}

TEST(RenderCommand, Mp4NeedsFfmpegOrWorks) {
  const std::string d = freshDir("cmd_mp4");
  fs::create_directories(d);
  auto o = smallOptions(d);
  o.frames = "0:1";
  o.movie_path = d + "/movie.mp4";
  Result r = run(runFile(), o);
  if (ffmpegAvailable()) {
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_TRUE(fs::exists(d + "/movie.mp4"));
  } else {
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d + "/movie.mp4"));
    EXPECT_FALSE(fs::exists(d + "/frame_000000.png")) << "checks must come before rendering";
  }
}

TEST(RenderCommand, MissingFile) {
  Result r = run(outputDir() + "/nope.h5", smallOptions(freshDir("cmd_missing")));
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("nope.h5"), std::string::npos) << r.err;
}

TEST(RenderCommand, ForeignFile) {
  const std::string p = outputDir() + "/cmd_foreign.h5";
  hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  Result r = run(p, smallOptions(freshDir("cmd_foreign")));
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("not a chipdem run file"), std::string::npos) << r.err;
}

TEST(RenderCommand, RunWithNoFrames) {
  const std::string p = outputDir() + "/cmd_noframes.h5";
  testing::writeRunFile(p, testing::testScene(), 0);
  const std::string d = freshDir("cmd_noframes");
  auto o = smallOptions(d);
  o.movie_path = outputDir() + "/cmd_noframes.ogv";
  fs::remove(o.movie_path);
  Result r = run(p, o);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("no frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o.movie_path));
}

TEST(RenderCommand, UnknownColorModeListsValidOnes) {
  auto o = smallOptions(freshDir("cmd_color"));
  o.render.color_mode = "rainbow";
  Result r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("rainbow"), std::string::npos);
  EXPECT_NE(r.err.find("camera, material, damage, velocity, stress"), std::string::npos) << r.err;
}

TEST(RenderCommand, UnwritableOutputFolder) {
  if (::geteuid() == 0) {
    // root ignores permissions: use a path below a regular file instead.
    const std::string blocker = outputDir() + "/cmd_blocker";
    std::ofstream(blocker) << "x";
    auto o = smallOptions(blocker + "/sub");
    Result r = run(runFile(), o);
    EXPECT_EQ(r.code, kExitIoError);  // as in every command
    EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
    return;
  }
  const std::string d = freshDir("cmd_readonly");
  fs::create_directories(d);
  ::chmod(d.c_str(), 0555);
  Result r = run(runFile(), smallOptions(d));
  ::chmod(d.c_str(), 0755);
  EXPECT_EQ(r.code, kExitIoError);  // as in every command
  EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
}

TEST(RenderCommand, ZeroSize) {
  int w = 1, h = 1;
  EXPECT_THROW(parseImageSize("0x0", w, h), RenderInputError);
  EXPECT_THROW(parseImageSize("640", w, h), RenderInputError);
  parseImageSize("640x360", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 360);
  auto o = smallOptions(freshDir("cmd_zero"));
  o.render.width_px = 0;
  o.render.height_px = 0;
  Result r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("0x0"), std::string::npos) << r.err;
}

TEST(RenderCommand, BadFrameRanges) {
  EXPECT_THROW(FrameRange::parse("3:1"), RenderInputError);
  EXPECT_THROW(FrameRange::parse("0:5:0"), RenderInputError);
  EXPECT_THROW(FrameRange::parse("a:b"), RenderInputError);
  EXPECT_EQ(FrameRange::parse("all").resolve(4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(FrameRange::parse("1:").resolve(4), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(FrameRange::parse("2").resolve(4), (std::vector<int>{2}));
  EXPECT_EQ(FrameRange::parse("0:9:4").resolve(4), (std::vector<int>{0}));
  auto o = smallOptions(freshDir("cmd_range"));
  o.frames = "7:9";
  Result r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("3 frames"), std::string::npos) << r.err;
}

TEST(RenderCommand, BadMovieTargetFailsBeforeRendering) {
  const std::string d = freshDir("cmd_badmovie");
  auto o = smallOptions(d);
  o.movie_path = d + "/movie.avi";
  Result r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find(".ogv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/frame_000000.png"));
  o.movie_path = outputDir() + "/no_such_folder/movie.ogv";
  r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
  o.movie_path = d + "/movie.ogv";
  o.fps = 0;
  r = run(runFile(), o);
  EXPECT_EQ(r.code, kExitBadInput);
}

TEST(MovieWriter, FailedEncodingLeavesNoPartialMovie) {
  const std::string d = freshDir("movie_fail");
  fs::create_directories(d);
  std::ofstream(d + "/frame_000000.png") << "not a png";
  EXPECT_THROW(writeMovie({d + "/frame_000000.png"}, d + "/m.ogv", 10), MovieError);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().extension(), ".png") << "left behind: " << e.path();
}

TEST(PlotCommand, WritesPngAndCsv) {
  const std::string d = freshDir("plot_ok");
  std::ostringstream out, err;
  ASSERT_EQ(plotCommand(runFile(), d, out, err), kExitOk) << err.str();
  for (const char* f : {"forces.png", "forces.csv", "tool_contour_pressure.png",
                        "tool_contour_abrasion.png", "tool_contour.csv"})
    EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
  std::ifstream csv(d + "/forces.csv");
  std::string first, header;
  std::getline(csv, first);
  std::getline(csv, header);
  EXPECT_NE(first.find("steady state from 0.2 mm"), std::string::npos) << first;  // 0.5 x 0.4 mm
  EXPECT_EQ(header, "time_s,cut_length_mm,F_c_N_per_mm,F_t_N_per_mm");
}

TEST(PlotCommand, BadInput) {
  std::ostringstream out, err;
  EXPECT_EQ(plotCommand(outputDir() + "/nope.h5", freshDir("plot_bad"), out, err),
            kExitBadInput);
  EXPECT_NE(err.str().find("nope.h5"), std::string::npos);
}

}  // namespace
}  // namespace chipdem::render
