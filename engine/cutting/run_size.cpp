#include "engine/cutting/run_size.h"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "engine/cutting/cutting_setup.h"

namespace chipdem {
namespace {

// 1234567 -> "1,234,567"; beyond what a long holds exactly, "1.23e+20" (or "inf").
std::string countText(double n) {
  if (!std::isfinite(n) || n >= 1e15) {
    std::ostringstream s;
    s.precision(3);
    s << n;
    return s.str();
  }
  std::string digits = std::to_string(std::llround(n));
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), ",");
  return digits;
}

std::string bytesText(double bytes) {
  std::ostringstream s;
  s.precision(3);
  if (!std::isfinite(bytes) || bytes >= 1e12) s << bytes / 1e12 << " TB";
  else if (bytes >= 1e9) s << bytes / 1e9 << " GB";
  else s << bytes / 1e6 << " MB";
  return s.str();
}

std::string durationText(double s) {
  std::ostringstream t;
  t.precision(3);
  if (!std::isfinite(s) || s >= 86400) t << s / 86400 << " days";
  else if (s >= 3600) t << s / 3600 << " h";
  else if (s >= 60) t << s / 60 << " min";
  else t << s << " s";
  return t.str();
}

double wallSeconds(double discs, double steps, int threads) {
  return discs * steps / (kEstimatedParticleStepsPerSecond * std::max(1, threads));
}

// The keys that make the workpiece what it is, with their values: for a refusal's message.
std::string workpieceKeys(const SceneSpec& s) {
  std::ostringstream t;
  t << "the workpiece is cut.cut_length_mm + specimen.margin_ahead_mm = " << s.cut.cut_length_mm << " + "
    << s.specimen.margin_ahead_mm << " mm wide (and specimen.margin_behind_mm = " << s.specimen.margin_behind_mm
    << " behind), cut.depth_of_cut_mm + specimen.margin_below_cut_mm = " << s.cut.depth_of_cut_mm << " + "
    << s.specimen.margin_below_cut_mm << " mm high, in discs of specimen.disc_diameter_um = "
    << s.specimen.disc_diameter_um;
  return t.str();
}

// The workpiece key of the largest value: the one to blame when no run could hold the scene.
std::string largestWorkpieceKey(const SceneSpec& s) {
  const std::pair<const char*, double> keys[] = {
      {"cut.cut_length_mm", s.cut.cut_length_mm},
      {"specimen.margin_ahead_mm", s.specimen.margin_ahead_mm},
      {"specimen.margin_behind_mm", s.specimen.margin_behind_mm},
      {"cut.depth_of_cut_mm", s.cut.depth_of_cut_mm},
      {"specimen.margin_below_cut_mm", s.specimen.margin_below_cut_mm}};
  const auto* largest = &keys[0];
  for (const auto& k : keys)
    if (k.second > largest->second) largest = &k;
  std::ostringstream t;
  t << largest->first << " = " << largest->second;
  return t.str();
}

}  // namespace

RunSize estimateRunSize(const SceneSpec& s, int threads) {
  const double d = s.specimen.disc_diameter_um * 1e-3;  // mm
  const double height = s.cut.depth_of_cut_mm + s.specimen.margin_below_cut_mm;
  const double width = s.cut.cut_length_mm + s.specimen.margin_ahead_mm;
  const double area = width * height + s.specimen.margin_behind_mm * s.specimen.margin_below_cut_mm;  // mm^2
  RunSize size;
  size.estimated = true;
  size.discs = area / (d * d * std::sqrt(3.0) / 2.0);  // a triangular lattice's area per disc
  size.bonds = 3 * size.discs;
  size.memory_bytes = size.discs * kBytesPerDisc;
  size.wall_s = wallSeconds(size.discs, size.steps, threads);
  return size;
}

RunSize measureRunSize(const CuttingSetup& setup, int threads) {
  RunSize size;
  size.discs = static_cast<double>(setup.world.particles.size());
  size.bonds = static_cast<double>(setup.world.bonds.size());
  size.steps = static_cast<double>(setup.total_steps);
  size.memory_bytes = size.discs * kBytesPerDisc;
  size.wall_s = wallSeconds(size.discs, size.steps, threads);
  return size;
}

std::string describeRunSize(const RunSize& z) {
  const std::string about = z.estimated ? "about " : "";
  std::string text = about + countText(z.discs) + " discs, " + about + countText(z.bonds) + " bonds";
  if (!z.estimated) text += ", " + countText(z.steps) + " steps";
  text += ", about " + bytesText(z.memory_bytes) + " of memory";
  if (!z.estimated) text += ", estimated wall time " + durationText(z.wall_s);
  return text;
}

double machineMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void checkRunSize(const RunSize& z, const SceneSpec& scene, const std::optional<RunSizeLimits>& limits,
                  double machine_memory) {
  // An estimate before the build may be off by a few per cent: refuse it only when clearly over.
  const double slack = z.estimated ? 1.5 : 1.0;
  if (!(z.discs <= kMaxIndexableDiscs))  // also NaN and infinity
    throw RunTooLarge(largestWorkpieceKey(scene) + " is too large: the workpiece would hold " +
                      (std::isfinite(z.discs) ? "about " + countText(z.discs) : std::string("too many")) +
                      " discs, more than the " + countText(kMaxIndexableDiscs) + " a run can hold (" +
                      workpieceKeys(scene) + ")");
  if (!limits) return;
  std::string over;
  if (z.discs > slack * limits->max_discs) over += ", discs above " + countText(limits->max_discs);
  if (z.steps > limits->max_steps) over += ", steps above " + countText(limits->max_steps);
  const double memory_limit = limits->max_memory_share * machine_memory;
  if (machine_memory > 0 && z.memory_bytes > memory_limit)
    over += ", memory above " + bytesText(memory_limit) + " (" + countText(100 * limits->max_memory_share) +
            " % of this machine's " + bytesText(machine_memory) + ")";
  if (over.empty()) return;
  throw RunTooLarge("the scene is too large: " + describeRunSize(z) + " (" + over.substr(2) + "); " +
                    workpieceKeys(scene) + "; check these values, or add --allow-large to run it anyway");
}

}  // namespace chipdem
