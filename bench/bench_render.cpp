// Frames per second of the frame renderer at 1280x720 for 10^4, 10^5 and 10^6 discs.
//   ./build/bench/chipdem_bench_render
// Each iteration is a full frame: colouring, VTK data update, draw, read-back (no PNG encoding).
//   BM_RenderFrame/N/0: the default framing (cutting zone, a few depths of cut around the tool;
//                       most discs of a large workpiece are outside the view)
//   BM_RenderFrame/N/1: the whole workpiece in view (every disc rasterised)
//   BM_RenderFrame/N/2: the default framing, camera mode with a sharp frame (--exposure-us 0):
//                       the exposure's sub-frames are what /N/0 costs beyond it
//   BM_WritePng:        PNG encoding of one 1280x720 frame, for the file-writing share
#include <benchmark/benchmark.h>
#include <vtkImageData.h>

#include <map>
#include <memory>

#include "render/frame_renderer.h"
#include "render/synthetic_state.h"

using namespace chipdem;

namespace {
const render::SyntheticRun& scene(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<render::SyntheticRun>> cache;
  auto& s = cache[n];
  if (!s)
    s = std::make_unique<render::SyntheticRun>(
        render::makeSyntheticCut(render::SyntheticCutOptions::forParticleCount(n)));
  return *s;
}

void BM_RenderFrame(benchmark::State& state) {
  const auto& s = scene(static_cast<std::size_t>(state.range(0)));
  render::RenderOptions o;
  o.width_px = 1280;
  o.height_px = 720;
  o.color_mode = "camera";
  if (state.range(1) == 2) o.camera.exposure_s = 0;
  if (state.range(1) == 1)
    o.framing.width_depths_of_cut =
        1.05 * s.run.geometry.workpiece_width_m / s.run.geometry.depth_of_cut_m;
  render::FrameRenderer r(o);
  r.setBonds(&s.bonds);
  r.render(s.run, s.frame);  // warm-up: shader compilation
  for (auto _ : state) {
    auto img = r.render(s.run, s.frame);
    benchmark::DoNotOptimize(img.Get());
  }
  state.counters["discs"] = static_cast<double>(s.run.particleCount());
  state.counters["subframes"] = r.lastSubframes();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

void BM_WritePng(benchmark::State& state) {
  const auto& s = scene(10000);
  render::RenderOptions o;
  render::FrameRenderer r(o);
  auto img = r.render(s.run, s.frame);
  for (auto _ : state) render::writePng(img, "/tmp/chipdem_bench_frame.png");
}
}  // namespace

BENCHMARK(BM_RenderFrame)
    ->ArgsProduct({{10000, 100000, 1000000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
