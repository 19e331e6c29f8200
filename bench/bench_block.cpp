// The bond phase's arithmetic alone: the block kernels (engine/laws/beam_block.h) on one block of
// intact lattice bonds that stays in L1, with no gather before them and no scatter after.
//   ./build/bench/chipdem_bench_block
//   BM_BlockLaw: evaluateUndamagedBlock; BM_BlockKernels: selectTypeConstants, the law and
//   screenBlockFailures, as the bond phase calls them for each block.
// Counter time_per_bond. Times the bonds per disc (3.0 in the lattice), it is the floor of the
// bond phase's cost per particle-step that no layout of the gathers and sums can go below
// (docs/performance.md, Session 12; bench/performance-report reads BM_BlockKernels' median).
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/laws/beam_block.h"

namespace {

using chipdem::BeamBlock;
using chipdem::BlockTypeTable;

// Quiet bonds of the three lattice directions, strained by up to 1e-4 and turned by up to
// 1 mrad: every one stays in the series' range (no second pass), as in the bonded lattice.
BeamBlock latticeBlock() {
  BeamBlock b{};
  const double rest = 7e-6, pi = std::acos(-1.0);
  for (int m = 0; m < BeamBlock::kSize; ++m) {
    const double angle = (m % 3) * pi / 3, turn = 1e-3 * std::sin(m), strain = 1e-4 * std::cos(m);
    b.dir_x[m] = std::cos(angle);
    b.dir_y[m] = std::sin(angle);
    b.rest_length[m] = rest;
    b.rx[m] = rest * (1 + strain) * std::cos(angle + turn);
    b.ry[m] = rest * (1 + strain) * std::sin(angle + turn);
    b.vx[m] = 1e-3 * std::sin(3.0 * m);
    b.vy[m] = 1e-3 * std::cos(5.0 * m);
    b.theta_i[m] = 2e-3 * std::sin(7.0 * m);
    b.theta_j[m] = 2e-3 * std::cos(11.0 * m);
    b.omega_i[m] = 10 * std::sin(13.0 * m);
    b.omega_j[m] = 10 * std::cos(17.0 * m);
    b.type[m] = m % 3;
    b.peak[m] = 0.1;
    b.disc_transverse[m] = 1e6;
    b.disc_shear[m] = 2e6;
  }
  return b;
}

// Constants of the order of the UD-CFRP preset's (values do not change the cost: no branch).
BlockTypeTable typeTable() {
  BlockTypeTable t{};
  for (int k = 0; k < 3; ++k) {
    t.axial_rigidity[k] = 1e5 * (k + 1);
    t.bending_rigidity[k] = 1e-6 * (k + 1);
    t.damping_time[k] = 1e-9;
    t.inv_area[k] = 1e10;
    t.bending_stress_factor[k] = 1e15;
    t.shear_stress_factor[k] = 1e10;
    t.normal[k] = 1 / 5e7;
    t.shear[k] = 1 / 8e7;
    t.compressive[k] = 1 / 2e8;
    t.hashin[k] = k == 1 ? 1.0 : 0.0;
  }
  return t;
}

void BM_BlockLaw(benchmark::State& state) {
  BeamBlock b = latticeBlock();
  chipdem::selectTypeConstants(b, BeamBlock::kSize, typeTable());
  for (auto _ : state) {
    chipdem::evaluateUndamagedBlock(b, BeamBlock::kSize, 1.0, 0.0);
    benchmark::ClobberMemory();
  }
  state.counters["time_per_bond"] = benchmark::Counter(
      BeamBlock::kSize, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BlockLaw);

void BM_BlockKernels(benchmark::State& state) {
  BeamBlock b = latticeBlock();
  const BlockTypeTable table = typeTable();
  for (auto _ : state) {
    chipdem::selectTypeConstants(b, BeamBlock::kSize, table);
    chipdem::evaluateUndamagedBlock(b, BeamBlock::kSize, 1.0, 0.0);
    chipdem::screenBlockFailures(b, BeamBlock::kSize);
    benchmark::ClobberMemory();
  }
  state.counters["time_per_bond"] = benchmark::Counter(
      BeamBlock::kSize, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BlockKernels);

}  // namespace

BENCHMARK_MAIN();
