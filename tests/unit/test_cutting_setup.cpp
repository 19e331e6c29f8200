// The cutting setup places the tool clear of the workpiece for every rake angle, at the depth
// of cut, and sizes the workpiece from the cut and its margins.
#include <gtest/gtest.h>

#include "engine/cutting/cutting_setup.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

SceneSpec sceneWith(std::vector<std::string> overrides) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = std::move(overrides);
  return loadScene(src);
}

class ToolStart : public ::testing::TestWithParam<double> {};

TEST_P(ToolStart, NoDiscTouchesTheToolAtTheStart) {
  const CuttingSetup s = buildCuttingSetup(sceneWith({"tool.rake_angle_deg=" + std::to_string(GetParam())}));
  const World& w = s.world;
  double closest = 1e300;
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    const Vec2 local = Vec2(w.particles.x[i], w.particles.y[i]) - w.tool.position;
    closest = std::min(closest, w.tool.shape->proximity(local).distance - w.particles.radius[i]);
  }
  EXPECT_GT(closest, 0.0) << "a disc overlaps the tool at t = 0";
  // The entry gap (cut.start_gap_um, 5 um) separates them, plus the entry face's lattice
  // roughness (discs are kept with their centre a radius inside the face: under one radius).
  EXPECT_LT(closest, 5e-6 + 0.5 * s.geometry.disc_diameter);
  EXPECT_DOUBLE_EQ(w.tool.position.y(), s.geometry.machined_surface_y);
}
INSTANTIATE_TEST_SUITE_P(Rakes, ToolStart, ::testing::Values(-30.0, -10.0, 0.0, 10.0, 45.0));

TEST(CuttingSetup, WorkpieceSizedFromTheCutAndMargins) {
  const CuttingSetup s = buildCuttingSetup(
      sceneWith({"cut.depth_of_cut_mm=0.05", "cut.cut_length_mm=0.2", "specimen.margin_below_cut_mm=0.1",
                 "specimen.margin_ahead_mm=0.07"}));
  EXPECT_DOUBLE_EQ(s.geometry.workpiece_height, 0.15e-3);
  EXPECT_DOUBLE_EQ(s.geometry.workpiece_width, 0.27e-3);
  EXPECT_DOUBLE_EQ(s.geometry.machined_surface_y, 0.1e-3);
}

}  // namespace
}  // namespace chipdem
