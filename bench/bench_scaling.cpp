// Cost per particle-step and memory per particle of the bonded cutting scene as it grows:
// the default material and resolution, the workpiece enlarged (cut length and margin below)
// to reach about N discs. The tool starts at its place before the entry face, so the timed
// steps are the bonded lattice's (bonds, pair list, gather, integration): what grows with N.
// Usage: chipdem_bench_scaling N [steps] [threads]   (one size per process: peak RSS is per run)
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/cutting/cutting_setup.h"
#include "engine/scene/number_format.h"
#include "engine/scene/scene_loader.h"

// Under valgrind --tool=callgrind --instr-atstart=no only the timed steps are simulated: the
// step's cache misses (and so its memory traffic) without the setup's (docs/performance.md).
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

namespace {

double peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024.0;  // Linux reports KiB
}

// Resident now (the setup's temporaries may have been returned to the system).
double currentResidentBytes() {
  long pages = 0, resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace chipdem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s N [steps] [threads]\n", argv[0]);
    return 2;
  }
  const double target = std::atof(argv[1]);
  const long steps = argc > 2 ? std::atol(argv[2]) : 400;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  // Default scene: 1,644 discs on 0.40 x 0.17 mm (+ floor). Scale both sides by sqrt(N / 1644).
  const double scale = std::sqrt(target / 1644.0);
  SceneSources src;
  src.overrides = {"cut.cut_length_mm=" + formatShortest(0.3 * scale),
                   "specimen.margin_ahead_mm=" + formatShortest(0.1 * scale),
                   "specimen.margin_behind_mm=" + formatShortest(0.05 * scale),
                   "specimen.margin_below_cut_mm=" + formatShortest(0.17 * scale - 0.05),
                   "tool.rake_face_length_mm=" + formatShortest(std::max(0.3, 0.17 * scale)),
                   "numerics.threads=" + std::to_string(threads)};
  const SceneSpec scene = loadScene(src);
  CuttingSetup setup = buildCuttingSetup(scene);
  const double setup_peak = peakResidentBytes();  // the specimen built, no step yet
  omp_set_num_threads(threads);
  Simulation sim(setup.world, setup.params);
  for (int k = 0; k < 50; ++k) sim.step();  // settle the first contact and list builds
  const auto t0 = std::chrono::steady_clock::now();
  CALLGRIND_START_INSTRUMENTATION;
  sim.advance(steps, [] { return true; });  // one team, as chipdem run has it
  CALLGRIND_STOP_INSTRUMENTATION;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double n = static_cast<double>(setup.world.particles.size());
  std::printf("particles %.0f bonds %zu threads %d steps %ld: %.1f ns/particle-step, %.2f M particle-steps/s, "
              "peak RSS %.0f bytes/particle (%.0f before the simulation, %.0f resident after the steps)\n",
              n, setup.world.bonds.size(), threads, steps, seconds / (n * steps) * 1e9,
              n * steps / seconds / 1e6, peakResidentBytes() / n, setup_peak / n,
              currentResidentBytes() / n);
  return 0;
}
