#include "engine/scene/scene_validation.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/number_format.h"

namespace chipdem {

namespace {

constexpr double kUmPerMm = 1000;

// A broken rule: the keys involved and what must hold between them.
struct Violation {
  std::vector<std::string> keys;
  std::string requirement;
};

using ConsistencyRule = std::function<std::optional<Violation>(const SceneSpec&)>;

std::optional<Violation> wedgeMustNotVanish(const SceneSpec& s) {
  const double sum = s.tool.rake_angle_deg + s.tool.clearance_angle_deg;
  if (sum < 90) return std::nullopt;
  return Violation{{"tool.rake_angle_deg", "tool.clearance_angle_deg"},
                   "rake + clearance = " + formatShortest(sum) + " deg must be < 90 deg, or the tool wedge vanishes"};
}

std::optional<Violation> cutDeeperThanOneDisc(const SceneSpec& s) {
  const double depth_um = s.cut.depth_of_cut_mm * kUmPerMm;
  if (depth_um >= s.specimen.disc_diameter_um) return std::nullopt;
  return Violation{{"cut.depth_of_cut_mm", "specimen.disc_diameter_um"},
                   "the depth of cut (" + formatShortest(depth_um) + " um) must be at least one disc diameter"};
}

std::optional<Violation> edgeRadiusWithinDepthOfCut(const SceneSpec& s) {
  const double depth_um = s.cut.depth_of_cut_mm * kUmPerMm;
  if (s.tool.edge_radius_um <= depth_um) return std::nullopt;
  return Violation{{"tool.edge_radius_um", "cut.depth_of_cut_mm"},
                   "the edge radius must not exceed the depth of cut (" + formatShortest(depth_um) + " um)"};
}

std::optional<Violation> forceSamplesAtLeastAsOftenAsFrames(const SceneSpec& s) {
  if (s.output.force_sample_interval_us <= s.output.frame_interval_us) return std::nullopt;
  return Violation{{"output.force_sample_interval_us", "output.frame_interval_us"},
                   "force samples must be at least as frequent as frames (interval <= frame interval)"};
}

std::optional<Violation> clampBandAtLeastOneDisc(const SceneSpec& s) {
  if (s.specimen.clamp_band_um >= s.specimen.disc_diameter_um) return std::nullopt;
  return Violation{{"specimen.clamp_band_um", "specimen.disc_diameter_um"},
                   "the clamped band must be at least one disc diameter wide"};
}

// Free on every side, the tool would push the workpiece away as a whole.
std::optional<Violation> someSideHoldsTheWorkpiece(const SceneSpec& s) {
  const SpecimenSpec& p = s.specimen;
  if (p.bottom_boundary != "free" || p.ahead_boundary != "free" || p.behind_boundary != "free")
    return std::nullopt;
  return Violation{{"specimen.bottom_boundary", "specimen.ahead_boundary", "specimen.behind_boundary"},
                   "at least one side must be \"clamped\" or \"absorbing\", or nothing holds the workpiece"};
}

std::optional<Violation> rakeFaceCoversDepthOfCut(const SceneSpec& s) {
  if (s.tool.rake_face_length_mm >= s.cut.depth_of_cut_mm) return std::nullopt;
  return Violation{{"tool.rake_face_length_mm", "cut.depth_of_cut_mm"},
                   "the rake face must be at least as long as the depth of cut"};
}

// The overlap check skips intact bonds (their own stiffness keeps the discs apart), so each bond
// type must crush before its discs overlap beyond numerics.max_overlap_fraction. In pure
// compression a bond reaches its strength at the strain strength / modulus, when its discs
// overlap by twice that in radii (the rest length is one diameter); softening, it crushes at an
// overlap of 2 G_crush / sigma_C (bond_softening.h), if that is larger. A bond crushing deeper
// let discs pass through one another unchecked.
std::string threeDigits(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

std::optional<Violation> bondsCrushBeforeDeepOverlap(const SceneSpec& s) {
  const std::pair<const char*, const BondTypeSpec*> types[] = {
      {"fibre", &s.bonds.fibre}, {"matrix", &s.bonds.matrix}, {"interface", &s.bonds.interface}};
  const double radius = 0.5 * s.specimen.disc_diameter_um * 1e-6;
  for (const auto& [name, type] : types) {
    const double strength = type->compressive_strength_MPa * 1e6;
    const double strain = strength / (type->youngs_modulus_GPa * 1e9);
    const double softened_radii = 2 * type->crushing_fracture_energy_J_per_m2 / strength / radius;
    const double overlap_radii = std::max(2 * strain, softened_radii);
    if (overlap_radii <= s.numerics.max_overlap_fraction) continue;
    const std::string prefix = std::string("bonds.") + name + ".";
    if (softened_radii > 2 * strain)
      return Violation{{prefix + "crushing_fracture_energy_J_per_m2", prefix + "compressive_strength_MPa",
                        "specimen.disc_diameter_um", "numerics.max_overlap_fraction"},
                       std::string("a ") + name + " bond crushed by softening ruptures at an overlap of " +
                           threeDigits(overlap_radii) + " radii (2 G_crush / sigma_C), beyond the overlap "
                           "bound: the crushing fracture energy must be at most " +
                           threeDigits(0.5 * s.numerics.max_overlap_fraction * radius * strength) + " J/m^2"};
    return Violation{{prefix + "compressive_strength_MPa", prefix + "youngs_modulus_GPa",
                      "numerics.max_overlap_fraction"},
                     std::string("a ") + name + " bond reaches its compressive strength only at a strain of " +
                         threeDigits(strain) + ", when its discs overlap by " + threeDigits(overlap_radii) +
                         " radii, beyond the overlap bound: raise the modulus or lower the compressive strength"};
  }
  return std::nullopt;
}

// A disturbance crosses about one disc per step; the activity pass runs every
// wake distance / (2.2 d) steps, so the wake distance must span a few discs.
std::optional<Violation> wakeDistanceSpansDiscs(const SceneSpec& s) {
  if (!s.numerics.sleep_far_field || s.numerics.sleep_wake_distance_um >= 3 * s.specimen.disc_diameter_um)
    return std::nullopt;
  return Violation{{"numerics.sleep_wake_distance_um", "specimen.disc_diameter_um"},
                   "with numerics.sleep_far_field = true the wake distance must be at least 3 disc diameters"};
}

const std::vector<ConsistencyRule>& consistencyRules() {
  static const std::vector<ConsistencyRule> rules = {
      wedgeMustNotVanish,         cutDeeperThanOneDisc,    edgeRadiusWithinDepthOfCut,
      forceSamplesAtLeastAsOftenAsFrames, clampBandAtLeastOneDisc, someSideHoldsTheWorkpiece,
      rakeFaceCoversDepthOfCut,
      bondsCrushBeforeDeepOverlap,
      wakeDistanceSpansDiscs,
  };
  return rules;
}

const KeyOrigin* originOf(const std::string& key, const KeyOrigins* origins) {
  if (!origins) return nullptr;
  const auto found = origins->find(key);
  return found == origins->end() ? nullptr : &found->second;
}

// "tool.rake_angle_deg = 50 (set at scene.toml:3:18)".
std::string describeKeyAndOrigin(const std::string& key, const SceneSpec& spec, const KeyOrigins* origins) {
  std::string text = key + " = " + formatKeyValue(*findSceneKey(key), spec);
  if (const KeyOrigin* origin = originOf(key, origins)) text += " (set at " + describeLocation(origin->where) + ")";
  return text;
}

SourceLocation latestLocation(const std::vector<std::string>& keys, const KeyOrigins* origins) {
  const KeyOrigin* latest = nullptr;
  for (const auto& key : keys) {
    const KeyOrigin* origin = originOf(key, origins);
    if (origin && (!latest || origin->sequence > latest->sequence)) latest = origin;
  }
  return latest ? latest->where : SourceLocation{"scene", 0, 0};
}

SceneError inconsistencyError(const Violation& violation, const SceneSpec& spec, const KeyOrigins* origins) {
  std::string message = "inconsistent scene: ";
  for (size_t i = 0; i < violation.keys.size(); ++i)
    message += (i ? ", " : "") + describeKeyAndOrigin(violation.keys[i], spec, origins);
  message += ": " + violation.requirement;
  return SceneError(latestLocation(violation.keys, origins), message);
}

}  // namespace

void checkSceneRanges(const SceneSpec& spec, const KeyOrigins* origins) {
  // Re-assigning each value to a scratch copy runs exactly the checks a loaded value gets.
  SceneSpec scratch = spec;
  KeyOrigins scratch_origins;
  for (const auto& key : sceneSchema()) {
    const KeyOrigin* origin = originOf(key.key, origins);
    const SourceLocation where = origin ? origin->where : SourceLocation{"scene", 0, 0};
    SceneValue value;
    switch (key.type) {
      case KeyType::Double: value = key.double_field(scratch); break;
      case KeyType::Integer: value = static_cast<long long>(key.integer_field(scratch)); break;
      case KeyType::Name: value = key.name_field(scratch); break;
      case KeyType::Flag: value = std::string(key.flag_field(scratch) ? "true" : "false"); break;
    }
    assignSceneValue(key, value, where, scratch, scratch_origins);
  }
}

void checkSceneConsistency(const SceneSpec& spec, const KeyOrigins* origins) {
  for (const auto& rule : consistencyRules()) {
    if (auto violation = rule(spec)) throw inconsistencyError(*violation, spec, origins);
  }
}

void validateScene(const SceneSpec& spec, const KeyOrigins* origins) {
  checkSceneRanges(spec, origins);
  checkSceneConsistency(spec, origins);
}

}  // namespace chipdem
