// Checkpoint and restart (issue 7): a run stopped and resumed (twice) is bit-identical to the
// same run uninterrupted; a checkpoint of another scene, or a damaged one, is refused.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/io/checkpoint.h"
#include "engine/io/run_reader.h"
#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"
#include "tests/physics/run_test_support.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;
using test::runOptionsIn;
using test::sameBits;

SceneSpec shortCut(double theta_deg = 45.0) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=0.05", "output.checkpoint_interval_us=1",
                   "specimen.fibre_orientation_deg=" + std::to_string(theta_deg)};
  return loadScene(src);
}

TEST(Checkpoint, InterruptedAndResumedRunIsBitIdentical) {
  const SceneSpec scene = shortCut();
  const RunOutcome full = runCut(scene, runOptionsIn(scene, "ckpt_full"));
  ASSERT_EQ(full.summary.status, RunStatus::Completed) << full.summary.message;
  EXPECT_FALSE(fs::exists(fs::path(full.h5_path).parent_path() / "checkpoint.h5"))
      << "a completed run leaves no checkpoint";
  const long total = full.summary.steps;
  ASSERT_GT(total, 300);

  // Stop first in the middle of the sample interval with the largest cutting force (the tool
  // is in contact, its springs are loaded, the accumulator is half full), between two periodic
  // checkpoints; resume, stop again, resume to the end.
  long stop1 = 0;
  {
    io::RunReader r(full.h5_path);
    const auto f = r.readForces();
    const auto peak = std::max_element(f.F_c_N_per_mm.begin(), f.F_c_N_per_mm.end()) - f.F_c_N_per_mm.begin();
    ASSERT_GT(f.F_c_N_per_mm[peak], 1.0) << "the tool never pushes hard: the test proves little";
    stop1 = std::lround((f.time_s[peak] - 0.5e-6 * scene.output.force_sample_interval_us) /
                        full.summary.time_step_s);
  }
  RunOptions opt = runOptionsIn(scene, "ckpt_resumed");
  opt.stop_after_steps = stop1;
  const RunOutcome first = runCut(scene, opt);
  ASSERT_EQ(first.summary.status, RunStatus::Interrupted) << first.summary.message;
  EXPECT_EQ(first.summary.steps, stop1);
  const fs::path checkpoint = fs::path(opt.out_dir) / "checkpoint.h5";
  ASSERT_TRUE(fs::exists(checkpoint));
  EXPECT_EQ(readCheckpointHeader(checkpoint.string()).step, stop1);

  opt.resume = true;
  opt.stop_after_steps = 2 * total / 3 + 3;
  const RunOutcome second = runCut(scene, opt);
  ASSERT_EQ(second.summary.status, RunStatus::Interrupted) << second.summary.message;
  EXPECT_EQ(second.summary.steps, 2 * total / 3 + 3);

  opt.stop_after_steps = 0;
  const RunOutcome last = runCut(scene, opt);
  ASSERT_EQ(last.summary.status, RunStatus::Completed) << last.summary.message;
  EXPECT_EQ(last.summary.steps, total);
  EXPECT_FALSE(fs::exists(checkpoint));

  const RunSummary& a = full.summary;
  const RunSummary& b = last.summary;
  EXPECT_EQ(a.mean_F_c_N_per_mm, b.mean_F_c_N_per_mm);
  EXPECT_EQ(a.std_F_c_N_per_mm, b.std_F_c_N_per_mm);
  EXPECT_EQ(a.mean_F_t_N_per_mm, b.mean_F_t_N_per_mm);
  EXPECT_EQ(a.std_F_t_N_per_mm, b.std_F_t_N_per_mm);
  EXPECT_EQ(a.bonds_broken, b.bonds_broken);
  EXPECT_EQ(a.energy_balance_error, b.energy_balance_error);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_GT(a.bonds_broken, 0) << "the cut should break bonds, or the test proves little";

  io::RunReader ra(full.h5_path), rb(last.h5_path);
  ASSERT_EQ(ra.frameCount(), rb.frameCount());
  for (int k = 0; k < ra.frameCount(); ++k) {
    const auto fa = ra.readFrame(k), fb = rb.readFrame(k);
    EXPECT_EQ(fa.step, fb.step) << "frame " << k;
    EXPECT_EQ(fa.position_m, fb.position_m) << "frame " << k;
    EXPECT_EQ(fa.rotation_rad, fb.rotation_rad) << "frame " << k;
  }
  const auto fa = ra.readForces(), fb = rb.readForces();
  ASSERT_GT(fa.size(), 10u);
  EXPECT_TRUE(sameBits(fa.time_s, fb.time_s));
  EXPECT_TRUE(sameBits(fa.F_c_N_per_mm, fb.F_c_N_per_mm));
  EXPECT_TRUE(sameBits(fa.F_t_N_per_mm, fb.F_t_N_per_mm));
  const auto ea = ra.readEnergy(), eb = rb.readEnergy();
  ASSERT_TRUE(ea && eb);
  EXPECT_TRUE(sameBits(ea->tool_work_J_per_mm, eb->tool_work_J_per_mm));
  EXPECT_TRUE(sameBits(ea->friction_dissipated_J_per_mm, eb->friction_dissipated_J_per_mm));
  EXPECT_TRUE(sameBits(ea->contact_J_per_mm, eb->contact_J_per_mm));
  const auto ba = ra.readBonds(), bb = rb.readBonds();
  ASSERT_TRUE(ba && bb);
  EXPECT_TRUE(sameBits(ba->broken_time_s, bb->broken_time_s));
  EXPECT_EQ(ba->failure_mode, bb->failure_mode);
  const auto ca = ra.readToolContour(), cb = rb.readToolContour();
  EXPECT_TRUE(sameBits(ca.normal_pressure_MPa, cb.normal_pressure_MPa));
  EXPECT_TRUE(sameBits(ca.abrasion_index_J_per_m2, cb.abrasion_index_J_per_m2));
  const auto sb = rb.readSummary();
  ASSERT_TRUE(sb.has_value());
  EXPECT_EQ(sb->status, "completed");
  EXPECT_EQ(sb->mean_F_c_N_per_mm, a.mean_F_c_N_per_mm);
}

// Stops a run of `scene` after `steps` steps in `name`; returns its options.
RunOptions interrupted(const SceneSpec& scene, const std::string& name, long steps = 100) {
  RunOptions opt = runOptionsIn(scene, name);
  opt.stop_after_steps = steps;
  const RunOutcome out = runCut(scene, opt);
  EXPECT_EQ(out.summary.status, RunStatus::Interrupted) << out.summary.message;
  opt.stop_after_steps = 0;
  opt.resume = true;
  return opt;
}

TEST(Checkpoint, CheckpointOfAnotherSceneIsRefused) {
  const SceneSpec a = shortCut(45.0), b = shortCut(90.0);
  // b stops earlier: its checkpoint counts fewer samples and frames than a's run.h5 holds.
  RunOptions opt_a = interrupted(a, "ckpt_scene_a", 1500);
  const RunOptions opt_b = interrupted(b, "ckpt_scene_b", 100);
  const fs::path saved = fs::path(opt_a.out_dir) / "saved.h5";
  fs::copy_file(fs::path(opt_a.out_dir) / "checkpoint.h5", saved);
  // Resuming with another scene than the checkpoint's.
  EXPECT_THROW(runCut(b, opt_a), CheckpointError);
  // A checkpoint copied from another run folder (its own scene, but not run.h5's).
  fs::copy_file(fs::path(opt_b.out_dir) / "checkpoint.h5", fs::path(opt_a.out_dir) / "checkpoint.h5",
                fs::copy_options::overwrite_existing);
  try {
    runCut(b, opt_a);
    FAIL() << "a checkpoint of another run folder was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
  // The refusals left run.h5 as it was: a's own checkpoint resumes it to the end.
  fs::copy_file(saved, fs::path(opt_a.out_dir) / "checkpoint.h5", fs::copy_options::overwrite_existing);
  EXPECT_EQ(runCut(a, opt_a).summary.status, RunStatus::Completed);
}

TEST(Checkpoint, DamagedCheckpointIsRefusedNamingTheFile) {
  const SceneSpec scene = shortCut();
  const RunOptions opt = interrupted(scene, "ckpt_damaged");
  const fs::path path = fs::path(opt.out_dir) / "checkpoint.h5";
  const auto size = fs::file_size(path);
  const fs::path saved = fs::path(opt.out_dir) / "saved.h5";
  fs::copy_file(path, saved);
  auto expectRefused = [&](const char* what) {
    try {
      runCut(scene, opt);
      ADD_FAILURE() << what << " checkpoint was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  };
  fs::resize_file(path, size / 2);
  expectRefused("a truncated");
  // Overwrite the superblock, and bytes in the raw data of two state arrays (which only the
  // checksum can see).
  auto rawOffset = [&](const char* dataset) {
    const hid_t file = H5Fopen(saved.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    haddr_t at = HADDR_UNDEF;  // its first chunk's
    hsize_t size = 0;
    H5Dget_chunk_info(d, space, 0, nullptr, nullptr, &at, &size);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(file);
    EXPECT_NE(at, HADDR_UNDEF) << dataset;
    return static_cast<std::uintmax_t>(at);
  };
  for (std::uintmax_t at : {std::uintmax_t{0}, rawOffset("particles/vx") + 16, rawOffset("simulation/x_at_build")}) {
    fs::copy_file(saved, path, fs::copy_options::overwrite_existing);
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(at));
    const char junk[8] = {'\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a'};
    f.write(junk, sizeof junk);
    f.close();
    expectRefused("a corrupted");
  }
  fs::remove(path);
  expectRefused("a missing");
  // The intact one still resumes to the end.
  fs::copy_file(saved, path);
  EXPECT_EQ(runCut(scene, opt).summary.status, RunStatus::Completed);
}

// kill -9 while a frame after the checkpoint was being written can leave its link in /frames
// but its object header never written: HDF5 can neither open nor delete that frame. The
// resume must still go through, and keep every frame written before the checkpoint.
TEST(Checkpoint, FrameHalfWrittenAfterTheCheckpointDoesNotStopTheResume) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=0.05", "output.checkpoint_interval_us=1", "output.frame_interval_us=0.1"};
  const SceneSpec scene = loadScene(src);
  const RunOptions opt = interrupted(scene, "ckpt_half_frame", 1500);
  const fs::path run = fs::path(opt.out_dir) / "run.h5";
  std::vector<std::vector<std::array<double, 2>>> before;
  {
    io::RunReader r(run.string());
    ASSERT_GE(r.frameCount(), 2) << "the test needs frames before the checkpoint";
    for (int k = 0; k < r.frameCount(); ++k) before.push_back(r.readFrame(k).position_m);
  }
  // A frame after the checkpoint's (a copy of the last), with its object header overwritten.
  const auto frameName = [](std::size_t k) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/%06zu", k);
    return std::string(name);
  };
  const std::string late = frameName(before.size());
  haddr_t header = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(run.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ocopy(f, frameName(before.size() - 1).c_str(), f, late.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0);
    H5O_info_t info;
    ASSERT_GE(H5Oget_info_by_name(f, late.c_str(), &info, H5P_DEFAULT), 0);
    header = info.addr;
    H5Fclose(f);
  }
  {
    std::fstream f(run, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(header));
    const std::vector<char> junk(64, '\x5a');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  // The damage is what it should be: HDF5 cannot delete that frame in place.
  {
    const fs::path probe = fs::path(opt.out_dir) / "probe.h5";
    fs::copy_file(run, probe, fs::copy_options::overwrite_existing);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = H5Fopen(probe.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_LT(H5Ldelete(f, late.c_str(), H5P_DEFAULT), 0) << "the damaged frame could be deleted in place";
    H5Fclose(f);
  }
  const RunOutcome resumed = runCut(scene, opt);
  ASSERT_EQ(resumed.summary.status, RunStatus::Completed) << resumed.summary.message;
  io::RunReader r(run.string());
  ASSERT_GT(r.frameCount(), static_cast<int>(before.size()));
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_EQ(r.readFrame(static_cast<int>(k)).position_m, before[k]) << k;
  EXPECT_FALSE(fs::exists(fs::path(opt.out_dir) / "run.h5.resume.tmp"));
}

// Rewrites a string attribute of the root of an HDF5 file.
void setRootString(const std::string& path, const char* name, const std::string& value) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Adelete(f, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}

TEST(Checkpoint, CheckpointOfAnotherVersionIsRefused) {
  const SceneSpec scene = shortCut();
  const RunOptions opt = interrupted(scene, "ckpt_version");
  const std::string path = (fs::path(opt.out_dir) / "checkpoint.h5").string();
  setRootString(path, "program_version", "0.0.1-other");
  try {
    runCut(scene, opt);
    FAIL() << "a checkpoint of another version was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("written by chipdem 0.0.1-other"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  setRootString(path, "format", "something-else");
  EXPECT_THROW(runCut(scene, opt), CheckpointError);
}

TEST(Checkpoint, DamagedRunFileIsRefusedOnResume) {
  const SceneSpec scene = shortCut();
  const RunOptions opt = interrupted(scene, "ckpt_damaged_run");
  const fs::path run = fs::path(opt.out_dir) / "run.h5";
  fs::resize_file(run, fs::file_size(run) / 3);
  try {
    runCut(scene, opt);
    FAIL() << "a truncated run.h5 was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(run.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chipdem
