// The camera mode: the bonded continuum (triangles of intact bonds, fibre strands along intact
// fibre bonds), the exposure's motion blur, the seeded sensor look and the options' errors.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstring>

#include "render/camera_look.h"
#include "render/color_modes.h"
#include "render/frame_renderer.h"
#include "render_test_support.h"

namespace chipdem::render {
namespace {

using testing::compareWithBaseline;
using testing::testScene;

constexpr int kW = 480, kH = 270;

vtkSmartPointer<vtkImageData> renderCamera(const CameraOptions& camera, const SyntheticRun& s = testScene()) {
  RenderOptions o;
  o.width_px = kW;
  o.height_px = kH;
  o.color_mode = "camera";
  o.camera = camera;
  FrameRenderer r(o);
  r.setBonds(&s.bonds);
  return r.render(s.run, s.frame);
}

bool sameBytes(vtkImageData* a, vtkImageData* b) {
  const std::size_t n = static_cast<std::size_t>(kW) * kH * 3;
  return std::memcmp(a->GetScalarPointer(), b->GetScalarPointer(), n) == 0;
}

// Three fibre discs in a row and one matrix disc above them: two fibre bonds, two triangles.
SyntheticRun smallLattice() {
  SyntheticRun s;
  const double d = 5e-6;
  const double xy[4][2] = {{0, 0}, {d, 0}, {2 * d, 0}, {0.5 * d, 0.866 * d}};
  for (int k = 0; k < 4; ++k) {
    s.run.radius_m.push_back(d / 2);
    s.run.kind.push_back(k < 3 ? 0 : 1);
    s.run.clamped.push_back(0);
    s.frame.position_m.push_back({xy[k][0], xy[k][1]});
    s.frame.velocity_m_per_s.push_back({0, 0});
  }
  const int bonds[5][3] = {{0, 1, 0}, {1, 2, 0}, {0, 3, 2}, {1, 3, 2}, {2, 3, 2}};
  for (const auto& b : bonds) {
    s.bonds.i.push_back(b[0]);
    s.bonds.j.push_back(b[1]);
    s.bonds.type.push_back(static_cast<std::uint8_t>(b[2]));
    s.bonds.broken_time_s.push_back(std::nan(""));
    s.bonds.failure_mode.push_back(0);
  }
  s.frame.time_s = 1e-6;
  return s;
}

TEST(CameraLook, TrianglesAndStrandsFollowTheIntactBonds) {
  SyntheticRun s = smallLattice();
  const BondNetwork net = buildBondNetwork(s.bonds, 4);
  EXPECT_EQ(net.triangle_discs.size(), 2u);
  EXPECT_EQ(net.fibre_bonds.size(), 2u);
  const std::vector<Rgb8> grey(4, Rgb8{100, 100, 100});
  CameraGeometry g;
  buildCameraGeometry(s.run, s.frame, net, grey, grey, 0.0, ViewBox{}, g);
  EXPECT_EQ(g.continuum->GetNumberOfPolys(), 2);
  EXPECT_EQ(g.strands->GetNumberOfPolys(), 2);
  EXPECT_EQ(g.nodes->GetNumberOfPoints(), 3);
  // Break the second fibre bond before the frame: its strand and its triangle go (a break in
  // the fibre, a gap in the matrix); a bond broken after the frame's time still holds.
  s.bonds.broken_time_s[1] = 0.5e-6;
  s.bonds.broken_time_s[2] = 2e-6;
  buildCameraGeometry(s.run, s.frame, net, grey, grey, 0.0, ViewBox{}, g);
  EXPECT_EQ(g.strands->GetNumberOfPolys(), 1);
  EXPECT_EQ(g.continuum->GetNumberOfPolys(), 1);
  // Out of view: nothing built.
  buildCameraGeometry(s.run, s.frame, net, grey, grey, 0.0, ViewBox{100, 100, 200, 200}, g);
  EXPECT_EQ(g.continuum->GetNumberOfPolys(), 0);
  EXPECT_EQ(g.strands->GetNumberOfPolys(), 0);
}

TEST(CameraLook, ExposureShiftsByTheVelocity) {
  SyntheticRun s = smallLattice();
  for (auto& v : s.frame.velocity_m_per_s) v = {10.f, 0.f};  // 10 m/s: 10 um in 1 us
  const BondNetwork net = buildBondNetwork(s.bonds, 4);
  const std::vector<Rgb8> grey(4, Rgb8{100, 100, 100});
  CameraGeometry g;
  buildCameraGeometry(s.run, s.frame, net, grey, grey, 1e-6, ViewBox{}, g);
  double p[3];
  g.nodes->GetPoint(0, p);
  EXPECT_NEAR(p[0], 10.0, 1e-4);
}

TEST(CameraMode, FibresBrighterThanMatrixAndDeterministic) {
  const auto& s = testScene();
  const auto* cam = findColorMode("camera");
  auto a = cam->colorize({s.run, s.frame, nullptr, std::nullopt, {}});
  auto b = cam->colorize({s.run, s.frame, nullptr, std::nullopt, {}});
  EXPECT_TRUE(a.rgb == b.rgb);
  ASSERT_EQ(a.continuum.size(), a.rgb.size());
  double fibre = 0, matrix = 0;
  int nf = 0, nm = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    EXPECT_EQ(a.rgb[i].r, a.rgb[i].g);  // monochrome
    EXPECT_EQ(a.rgb[i].g, a.rgb[i].b);
    if (s.frame.damage[i] > 0.05) continue;
    (s.run.kind[i] == 0 ? fibre : matrix) += a.rgb[i].g;
    (s.run.kind[i] == 0 ? nf : nm) += 1;
  }
  ASSERT_GT(nf, 100);
  ASSERT_GT(nm, 100);
  EXPECT_GT(fibre / nf, matrix / nm + 80);
}

TEST(CameraMode, ExposureBlursAndSensorLookIsSeeded) {
  CameraOptions sharp;
  sharp.exposure_s = 0;
  CameraOptions blurred;
  blurred.exposure_s = 10e-6;  // the longest at 100,000 frames/s
  const auto a = renderCamera(sharp), b = renderCamera(blurred);
  EXPECT_GT(testing::imageError(a, b), testing::kImageDiffThreshold) << "a 10 us exposure left the frame sharp";
  CameraOptions look;
  look.sensor_noise = 6;
  look.vignetting = 0.5;
  const auto c = renderCamera(look), d = renderCamera(look);
  EXPECT_TRUE(sameBytes(c, d)) << "the same seed gave different noise";
  look.noise_seed = 2;
  EXPECT_FALSE(sameBytes(c, renderCamera(look)));
  auto cmp = compareWithBaseline(c, "frame_camera_sensor");
  EXPECT_TRUE(cmp.same) << cmp.message;
}

TEST(CameraMode, BadCameraOptionsNameTheOption) {
  auto message = [](CameraOptions c) {
    try {
      validateCameraOptions(c);
    } catch (const RenderInputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CameraOptions c;
  c.exposure_s = 20e-6;
  EXPECT_NE(message(c).find("--exposure-us 20 is longer than the frame interval 10 us"), std::string::npos)
      << message(c);
  c = {};
  c.frame_rate_per_s = 0;
  EXPECT_NE(message(c).find("--camera-fps 0"), std::string::npos);
  c = {};
  c.sensor_noise = -1;
  EXPECT_NE(message(c).find("--sensor-noise -1"), std::string::npos);
  c = {};
  c.vignetting = 2;
  EXPECT_NE(message(c).find("--vignetting 2"), std::string::npos);
  EXPECT_EQ(message(CameraOptions{}), "");
  EXPECT_EQ(cameraKeyText(CameraOptions{}), "100 000 frames/s, exposure 1 \xC2\xB5s");
}

}  // namespace
}  // namespace chipdem::render
