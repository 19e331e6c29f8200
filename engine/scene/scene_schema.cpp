#include "engine/scene/scene_schema.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "engine/laws/law_names.h"
#include "engine/scene/number_format.h"
#include "engine/scene/material_presets.h"
#include "engine/scene/presets.h"

namespace chipdem {

namespace {

// The dotted key and the member it names are the same text, so they cannot drift apart.
#define CHIPDEM_SCENE_FIELD(path) #path, [](SceneSpec& s) -> decltype(auto) { return (s.path); }

Bound incl(double value) { return {value, true}; }
Bound excl(double value) { return {value, false}; }
NumericRange between(Bound lower, Bound upper) { return {lower, upper}; }
NumericRange positive() { return {excl(0), std::nullopt}; }
NumericRange nonNegative() { return {incl(0), std::nullopt}; }
NumericRange atLeast(double value) { return {incl(value), std::nullopt}; }

template <class Access>
KeyDescriptor numberKey(const std::string& key, Access access, NumericRange range, const std::string& description) {
  using Field = std::remove_reference_t<decltype(access(std::declval<SceneSpec&>()))>;
  KeyDescriptor descriptor{key, KeyType::Double, description, range};
  if constexpr (std::is_same_v<Field, double>) {
    descriptor.double_field = access;
  } else {
    static_assert(std::is_same_v<Field, int>, "scene keys are double, int or std::string");
    descriptor.type = KeyType::Integer;
    descriptor.integer_field = access;
  }
  return descriptor;
}

template <class Access>
KeyDescriptor flagKey(const std::string& key, Access access, const std::string& description) {
  KeyDescriptor descriptor{key, KeyType::Flag, description, {}};
  descriptor.flag_field = access;
  return descriptor;
}

KeyDescriptor nameKey(const std::string& key, NameAccessor access, AllowedNames allowed, const std::string& description) {
  KeyDescriptor descriptor{key, KeyType::Name, description, {}};
  descriptor.allowed_names = allowed;
  descriptor.name_field = access;
  return descriptor;
}

// The three bond types share a layout; their accessors differ only in the member they pick.
template <BondTypeSpec BondsSpec::*Type>
void appendBondTypeKeys(std::vector<KeyDescriptor>& k, const std::string& table, const std::string& what) {
  const std::string prefix = "bonds." + table + ".";
  k.push_back(numberKey(prefix + "youngs_modulus_GPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).youngs_modulus_GPa; },
                        between(excl(0), incl(2000)), what + ": Young's modulus E_mu of the cohesive beam, GPa"));
  k.push_back(numberKey(prefix + "beam_width_ratio",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).beam_width_ratio; },
                        between(excl(0), incl(2)), what + ": beam width as a multiple of the disc diameter, 1"));
  k.push_back(numberKey(prefix + "tensile_strength_MPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).tensile_strength_MPa; },
                        between(excl(0), incl(100000)),
                        what + ": maximum normal (axial + bending) stress before failure, MPa"));
  k.push_back(numberKey(prefix + "shear_strength_MPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).shear_strength_MPa; },
                        between(excl(0), incl(100000)), what + ": maximum shear stress before failure, MPa"));
  k.push_back(numberKey(prefix + "compressive_strength_MPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).compressive_strength_MPa; },
                        between(excl(0), incl(100000)),
                        what + ": maximum compressive axial stress of the section before it crushes, MPa"));
  k.push_back(numberKey(prefix + "fracture_energy_mode_I_J_per_m2",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).fracture_energy_mode_I_J_per_m2; },
                        between(incl(0), incl(1e6)),
                        what + ": mode-I (opening) fracture energy G_Ic dissipated by softening past the "
                               "strength, J/m^2 of the section (0: brittle)"));
  k.push_back(numberKey(prefix + "fracture_energy_mode_II_J_per_m2",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).fracture_energy_mode_II_J_per_m2; },
                        between(incl(0), incl(1e6)),
                        what + ": mode-II (sliding) fracture energy G_IIc, J/m^2 of the section (0: brittle)"));
  k.push_back(numberKey(prefix + "mixed_mode_exponent",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).mixed_mode_exponent; },
                        between(incl(0.5), incl(5)),
                        what + ": Benzeggagh-Kenane exponent eta of the mixed-mode energy "
                               "G_Ic + (G_IIc - G_Ic) (G_II/G)^eta, 1 (carbon/epoxy 1.4-2.3)"));
  k.push_back(numberKey(prefix + "crushing_fracture_energy_J_per_m2",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).crushing_fracture_energy_J_per_m2; },
                        between(incl(0), incl(1e6)),
                        what + ": energy dissipated by crushing of the section past the compressive "
                               "strength, J/m^2 of the section (0: brittle)"));
  k.push_back(nameKey(prefix + "failure_rule", [](SceneSpec& s) -> std::string& { return (s.bonds.*Type).failure_rule; },
                      bondFailureRuleNames,
                      what + ": what fails it: \"bond-stress\" (its own normal and shear stress) or "
                             "\"hashin-matrix\" (Hashin's matrix mode on its discs' mean stress)"));
  k.push_back(numberKey(prefix + "transverse_strength_MPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).transverse_strength_MPa; },
                        between(excl(0), incl(100000)),
                        what + ": hashin-matrix: transverse tensile strength Y_T of the disc stress, MPa"));
  k.push_back(numberKey(prefix + "in_plane_shear_strength_MPa",
                        [](SceneSpec& s) -> double& { return (s.bonds.*Type).in_plane_shear_strength_MPa; },
                        between(excl(0), incl(100000)),
                        what + ": hashin-matrix: in-plane shear strength S12 of the disc stress, MPa"));
}

std::vector<KeyDescriptor> buildSchema() {
  std::vector<KeyDescriptor> k;
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(preset), presetNames,
                      "resolution/numerics preset applied before the scene file's own keys"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(material), materialNames,
                      "material preset (calibrated bonds) of the disc diameter, applied after the "
                      "resolution preset; \"none\": the [bonds] keys as they stand"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.disc_diameter_um), between(excl(0), incl(1000)),
                        "disc (particle) diameter, um"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.fibre_orientation_deg), between(incl(0), excl(180)),
                        "fibre angle from the cutting direction +x, counter-clockwise, deg"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.fibre_volume_fraction), between(excl(0), incl(1)),
                        "share of the discs that are fibre, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.fibre_density_kg_per_m3), between(excl(0), incl(30000)),
                        "fibre density, kg/m^3"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.matrix_density_kg_per_m3), between(excl(0), incl(30000)),
                        "matrix density, kg/m^3"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.margin_below_cut_mm), positive(),
                        "material kept below the machined surface, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.margin_ahead_mm), nonNegative(),
                        "material kept ahead of the tool's final position, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.margin_behind_mm), nonNegative(),
                        "machined floor (below the cut) kept behind the tool's start, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.clamp_band_um), positive(),
                        "width of the clamped band of each clamped side, um"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(specimen.bottom_boundary), boundaryKindNames,
                      "what holds the workpiece's bottom face"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(specimen.ahead_boundary), boundaryKindNames,
                      "what holds the workpiece's far face, ahead of the tool"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(specimen.behind_boundary), boundaryKindNames,
                      "what holds the machined floor's face behind the tool's start"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(specimen.entry_ramp_mm), nonNegative(),
                        "length over which the free surface rises from the cut plane to the full depth "
                        "of cut at the workpiece's front face, mm (0: a vertical front face)"));

  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(bonds.law), bondLawNames, "cohesive bond law between bonded discs"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(bonds.damping_ratio), between(incl(0), incl(1)),
                        "bond dashpot on the relative velocity, ratio of critical damping, 1"));
  appendBondTypeKeys<&BondsSpec::fibre>(k, "fibre", "fibre bond");
  appendBondTypeKeys<&BondsSpec::matrix>(k, "matrix", "matrix bond");
  appendBondTypeKeys<&BondsSpec::interface>(k, "interface", "interface bond");

  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(contacts.normal_law), normalContactLawNames,
                      "normal force law of disc-disc contacts"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(contacts.tangential_law), tangentialContactLawNames,
                      "tangential (friction) law of disc-disc contacts"));
  k.push_back(nameKey(CHIPDEM_SCENE_FIELD(contacts.cohesive_law), cohesiveContactLawNames,
                      "cohesion between touching unbonded discs"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(contacts.normal_modulus_GPa), between(excl(0), incl(2000)),
                        "contact modulus; normal stiffness K = modulus * out-of-plane thickness, GPa"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(contacts.tangential_stiffness_ratio), between(excl(0), incl(1)),
                        "tangential to normal contact stiffness K_t / K, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(contacts.damping_ratio), between(incl(0), incl(1)),
                        "contact dashpot, ratio of critical damping, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(contacts.friction_coefficient), between(incl(0), incl(2)),
                        "disc-disc Coulomb friction coefficient mu, 1"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.rake_angle_deg), between(incl(-45), incl(60)),
                        "rake angle from the normal to the cut surface, positive leans back, deg"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.clearance_angle_deg), between(excl(0), incl(45)),
                        "flank face angle above the machined surface, deg"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.edge_radius_um), nonNegative(),
                        "cutting edge radius (0: sharp), um"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.normal_modulus_GPa), between(excl(0), incl(2000)),
                        "tool contact modulus; K_tool = modulus * thickness, GPa"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.tangential_stiffness_ratio), between(excl(0), incl(1)),
                        "tool tangential to normal contact stiffness, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.damping_ratio), between(incl(0), incl(1)),
                        "tool contact dashpot, ratio of critical damping, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.friction_coefficient), between(incl(0), incl(2)),
                        "tool-disc Coulomb friction coefficient, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.rake_face_length_mm), positive(),
                        "length of the rake face modelled, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(tool.flank_face_length_mm), positive(),
                        "length of the flank face modelled, mm"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(cut.depth_of_cut_mm), between(excl(0), incl(10)),
                        "uncut chip thickness, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(cut.cut_length_mm), positive(), "distance the tool travels, mm"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(cut.cutting_speed_m_per_s), between(excl(0), incl(1000)),
                        "tool speed in the cutting direction, m/s"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(cut.start_gap_um), nonNegative(),
                        "gap between the tool edge and the workpiece at t = 0, um"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.time_step_safety_factor), between(excl(0), incl(2)),
                        "time step as a multiple of the critical step, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.mass_scaling_factor), atLeast(1),
                        "factor on all densities (1: no mass scaling), 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.global_damping_per_us), nonNegative(),
                        "mass-proportional viscous damping rate, 1/us"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.neighbour_skin_fraction), between(excl(0), incl(1)),
                        "Verlet neighbour skin as a fraction of the disc diameter, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.max_overlap_fraction), between(excl(0), incl(1)),
                        "stop when an overlap exceeds this share of a radius, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.max_energy_balance_error), between(excl(0), incl(1)),
                        "stop when |energy balance error| / work exceeds this, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.threads), between(incl(0), incl(4096)),
                        "OpenMP threads (0: OpenMP default), count"));
  k.push_back(flagKey(CHIPDEM_SCENE_FIELD(numerics.sleep_far_field),
                      "freeze discs far from the tool and at rest (not integrated, bonds frozen), flag"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.sleep_speed_threshold_m_per_s), positive(),
                        "a disc faster than this (|v| or |omega| r) keeps its surroundings awake, m/s"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(numerics.sleep_wake_distance_um), positive(),
                        "discs this close to a moving disc or to the tool stay awake, um"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(output.frame_interval_us), positive(),
                        "simulated time between stored frames, us"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(output.force_sample_interval_us), positive(),
                        "simulated time between tool force samples, us"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(output.checkpoint_interval_us), nonNegative(),
                        "simulated time between checkpoints (DIR/checkpoint.h5), us; 0: off"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(output.checkpoint_interval_wall_s), nonNegative(),
                        "wall-clock time between checkpoints, s; 0: off"));

  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(probes.contour_bin_um), positive(),
                        "bin length along the tool contour for pressure/shear profiles, um"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(probes.steady_state_start_fraction), between(incl(0), incl(0.95)),
                        "share of the cut length before steady-state statistics start, 1"));
  k.push_back(numberKey(CHIPDEM_SCENE_FIELD(probes.target_standard_error), between(incl(0), excl(1)),
                        "stop the cut once the batch-means standard error of the steady F_c and F_t is at most "
                        "this share of the mean (cut.cut_length_mm the upper bound), 1; 0: off"));
  return k;
}

#undef CHIPDEM_SCENE_FIELD

std::string formatBound(double value) { return formatShortest(value); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

bool NumericRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (lower && (lower->closed ? value < lower->value : value <= lower->value)) return false;
  if (upper && (upper->closed ? value > upper->value : value >= upper->value)) return false;
  return true;
}

std::string NumericRange::describe() const {
  if (lower && upper) {
    return std::string(lower->closed ? "[" : "(") + formatBound(lower->value) + ", " + formatBound(upper->value) +
           (upper->closed ? "]" : ")");
  }
  if (lower) return std::string(lower->closed ? ">= " : "> ") + formatBound(lower->value);
  if (upper) return std::string(upper->closed ? "<= " : "< ") + formatBound(upper->value);
  return "a finite number";
}

std::string KeyDescriptor::table() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

std::string KeyDescriptor::leaf() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string KeyDescriptor::describeValid() const {
  if (type == KeyType::Flag) return "true or false";
  if (type == KeyType::Name) {
    std::string text = "one of ";
    const auto names = allowed_names();
    for (size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + quoteTomlString(names[i]);
    return text;
  }
  const std::string kind = type == KeyType::Integer ? "an integer" : "a finite number";
  if (!range.lower && !range.upper) return kind;
  if (range.lower && range.upper) return kind + " in " + range.describe();
  return kind + " " + range.describe();
}

const std::vector<KeyDescriptor>& sceneSchema() {
  static const std::vector<KeyDescriptor> schema = buildSchema();
  return schema;
}

const KeyDescriptor* findSceneKey(const std::string& dotted_key) {
  for (const auto& descriptor : sceneSchema()) {
    if (descriptor.key == dotted_key) return &descriptor;
  }
  return nullptr;
}

const std::vector<std::string>& sceneTableNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> tables;
    for (const auto& descriptor : sceneSchema()) {
      std::string table = descriptor.table();
      while (!table.empty()) {
        bool known = false;
        for (const auto& t : tables) known = known || t == table;
        if (!known) tables.push_back(table);
        const auto dot = table.rfind('.');
        table = dot == std::string::npos ? std::string() : table.substr(0, dot);
      }
    }
    return tables;
  }();
  return names;
}

std::string quoteTomlString(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string formatKeyValue(const KeyDescriptor& key, const SceneSpec& spec) {
  SceneSpec& readable = const_cast<SceneSpec&>(spec);  // accessors only read here
  switch (key.type) {
    case KeyType::Double: return formatShortest(key.double_field(readable));
    case KeyType::Integer: return std::to_string(key.integer_field(readable));
    case KeyType::Name: return quoteTomlString(key.name_field(readable));
    case KeyType::Flag: return key.flag_field(readable) ? "true" : "false";
  }
  return {};
}

std::vector<std::string> boundaryKindNames() { return {"clamped", "absorbing", "free"}; }

std::vector<std::string> differingKeys(const SceneSpec& a, const SceneSpec& b) {
  SceneSpec& left = const_cast<SceneSpec&>(a);  // accessors only read here
  SceneSpec& right = const_cast<SceneSpec&>(b);
  std::vector<std::string> keys;
  for (const auto& descriptor : sceneSchema()) {
    bool same = true;
    switch (descriptor.type) {
      case KeyType::Double: same = sameBits(descriptor.double_field(left), descriptor.double_field(right)); break;
      case KeyType::Integer: same = descriptor.integer_field(left) == descriptor.integer_field(right); break;
      case KeyType::Name: same = descriptor.name_field(left) == descriptor.name_field(right); break;
      case KeyType::Flag: same = descriptor.flag_field(left) == descriptor.flag_field(right); break;
    }
    if (!same) keys.push_back(descriptor.key);
  }
  return keys;
}

}  // namespace chipdem
