#include "engine/cutting/cutting_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/laws/contact_laws.h"
#include "engine/laws/law_names.h"
#include "engine/integrator/domain.h"
#include "engine/specimen/lattice_builder.h"

namespace chipdem {
namespace {

constexpr double kDeg = M_PI / 180.0;

BeamSection sectionFrom(const BondTypeSpec& s, double diameter, double thickness) {
  BeamSection b;
  b.youngs_modulus = s.youngs_modulus_GPa * 1e9;
  b.width = s.beam_width_ratio * diameter;
  b.thickness = thickness;
  b.tensile_strength = s.tensile_strength_MPa * 1e6;
  b.shear_strength = s.shear_strength_MPa * 1e6;
  b.compressive_strength = s.compressive_strength_MPa * 1e6;
  b.fracture_energy_mode_I = s.fracture_energy_mode_I_J_per_m2;
  b.fracture_energy_mode_II = s.fracture_energy_mode_II_J_per_m2;
  b.mixed_mode_exponent = s.mixed_mode_exponent;
  b.crushing_fracture_energy = s.crushing_fracture_energy_J_per_m2;
  const std::vector<std::string> rules = bondFailureRuleNames();
  const auto rule = std::find(rules.begin(), rules.end(), s.failure_rule);
  if (rule == rules.end()) throw std::invalid_argument("unknown bond failure rule \"" + s.failure_rule + "\"");
  b.failure_rule = static_cast<FailureRule>(rule - rules.begin());
  b.transverse_strength = s.transverse_strength_MPa * 1e6;
  b.in_plane_shear_strength = s.in_plane_shear_strength_MPa * 1e6;
  return b;
}

ContactParams contactFrom(double modulus_GPa, double tangential_ratio, double damping,
                          double friction, double thickness) {
  ContactParams c;
  c.normal_stiffness = modulus_GPa * 1e9 * thickness;
  c.tangential_stiffness = tangential_ratio * c.normal_stiffness;
  c.damping_ratio = damping;
  c.friction_coefficient = friction;
  return c;
}

ToolGeometry toolGeometryFrom(const ToolSpec& t) {
  ToolGeometry g;
  g.rake_angle_rad = t.rake_angle_deg * kDeg;
  g.clearance_angle_rad = t.clearance_angle_deg * kDeg;
  g.edge_radius = t.edge_radius_um * 1e-6;
  g.rake_face_length = t.rake_face_length_mm * 1e-3;
  g.flank_face_length = t.flank_face_length_mm * 1e-3;
  return g;
}

// Kelvin-Voigt time constant giving damping ratio zeta on a bond's axial mode between two
// discs of the lighter kind.
double bondDampingTime(const BeamSection& s, double length, double light_mass, double zeta) {
  const double k_axial = s.youngs_modulus * s.area() / length;
  const double omega = std::sqrt(k_axial / (0.5 * light_mass));
  return 2.0 * zeta / omega;
}

SideKind sideKindFrom(const std::string& name) {
  if (name == "clamped") return SideKind::Clamped;
  if (name == "absorbing") return SideKind::Absorbing;
  if (name == "free") return SideKind::Free;
  throw std::invalid_argument("unknown boundary kind \"" + name + "\"");  // the schema checked it
}

// Each absorbing side's springs stand for the material beyond it at its distance R from the
// cut (absorbing_boundary.h): the bottom's from the cutting plane, the far face's from the
// cut's end, the floor's face from the cut's start; at least the depth of cut.
void addAbsorbingSides(const LatticeSpec& lattice, const LatticeSides& sides, const CuttingGeometry& g, World& w) {
  const auto distance = [&](double d) { return std::max(d, g.depth_of_cut); };
  if (lattice.bottom == SideKind::Absorbing) addAbsorbingSide(w, sides.bottom, distance(g.machined_surface_y));
  if (lattice.ahead == SideKind::Absorbing) addAbsorbingSide(w, sides.ahead, distance(g.workpiece_width - g.cut_length));
  if (lattice.behind == SideKind::Absorbing) addAbsorbingSide(w, sides.behind, distance(lattice.floor_behind));
}

}  // namespace

void applyMaterial(const SceneSpec& scene, World& w) {
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  const BondsSpec& bs = scene.bonds;
  w.bonds.sections[static_cast<int>(BondType::Fibre)] = sectionFrom(bs.fibre, d, w.thickness);
  w.bonds.sections[static_cast<int>(BondType::Matrix)] = sectionFrom(bs.matrix, d, w.thickness);
  w.bonds.sections[static_cast<int>(BondType::Interface)] =
      sectionFrom(bs.interface, d, w.thickness);
  const double light_mass = *std::min_element(w.particles.mass.begin(), w.particles.mass.end());
  for (int t = 0; t < kBondTypeCount; ++t)
    w.bonds.damping_time_by_type[t] =
        bondDampingTime(w.bonds.sections[t], d, light_mass, bs.damping_ratio);
  w.finaliseBonds();
  const ContactsSpec& cs = scene.contacts;
  w.particle_contact = contactFrom(cs.normal_modulus_GPa, cs.tangential_stiffness_ratio,
                                   cs.damping_ratio, cs.friction_coefficient, w.thickness);
  w.contact_law = contactLawChoice(cs.normal_law, cs.tangential_law, cs.cohesive_law);
  w.deriveCrackContacts();
}

Domain cuttingDomain(const CuttingSetup& setup) {
  const World& w = setup.world;
  const CuttingGeometry& g = setup.geometry;
  Domain d{Vec2::Constant(1e300), Vec2::Constant(-1e300)};
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    d.lo = d.lo.cwiseMin(Vec2(w.particles.x[i], w.particles.y[i]));
    d.hi = d.hi.cwiseMax(Vec2(w.particles.x[i], w.particles.y[i]));
  }
  if (w.tool.shape) {
    const Vec2 travel(g.cutting_speed * setup.params.time_step * setup.total_steps, 0);
    for (const Vec2& at : {Vec2(w.tool.position), Vec2(w.tool.position + travel)}) {
      d.lo = d.lo.cwiseMin(at + w.tool.shape->boundsMin());
      d.hi = d.hi.cwiseMax(at + w.tool.shape->boundsMax());
    }
  }
  const double margin = g.cut_length + g.depth_of_cut;
  d.lo -= Vec2::Constant(margin);
  d.hi += Vec2::Constant(margin);
  return d;
}

CuttingSetup buildCuttingSetup(const SceneSpec& scene) {
  CuttingSetup out;
  CuttingGeometry& g = out.geometry;
  const double d = scene.specimen.disc_diameter_um * 1e-6;
  g.disc_diameter = d;
  g.thickness = d;  // results per unit width do not depend on it: mass and stiffness scale alike
  g.depth_of_cut = scene.cut.depth_of_cut_mm * 1e-3;
  g.cut_length = scene.cut.cut_length_mm * 1e-3;
  g.workpiece_height = g.depth_of_cut + scene.specimen.margin_below_cut_mm * 1e-3;
  g.workpiece_width = g.cut_length + scene.specimen.margin_ahead_mm * 1e-3;
  g.machined_surface_y = g.workpiece_height - g.depth_of_cut;
  g.cutting_speed = scene.cut.cutting_speed_m_per_s;
  g.steady_state_from_cut = scene.probes.steady_state_start_fraction * g.cut_length;

  World& w = out.world;
  w.thickness = g.thickness;
  const double mass_scale = scene.numerics.mass_scaling_factor;
  LatticeSpec lattice;
  lattice.disc_diameter = d;
  lattice.fibre_orientation_rad = scene.specimen.fibre_orientation_deg * kDeg;
  lattice.fibre_volume_fraction = scene.specimen.fibre_volume_fraction;
  lattice.width = g.workpiece_width;
  lattice.height = g.workpiece_height;
  lattice.floor_behind = scene.specimen.margin_behind_mm * 1e-3;
  lattice.floor_height = g.machined_surface_y;
  lattice.entry_ramp = scene.specimen.entry_ramp_mm * 1e-3;
  lattice.clamp_band = scene.specimen.clamp_band_um * 1e-6;
  lattice.bottom = sideKindFrom(scene.specimen.bottom_boundary);
  lattice.ahead = sideKindFrom(scene.specimen.ahead_boundary);
  lattice.behind = sideKindFrom(scene.specimen.behind_boundary);
  lattice.fibre_density = scene.specimen.fibre_density_kg_per_m3 * mass_scale;
  lattice.matrix_density = scene.specimen.matrix_density_kg_per_m3 * mass_scale;
  lattice.thickness = g.thickness;
  const LatticeSides sides = buildLattice(lattice, w);
  if (w.particles.size() == 0)
    throw std::invalid_argument("the workpiece holds no disc: enlarge it or refine the discs");

  applyMaterial(scene, w);
  addAbsorbingSides(lattice, sides, g, w);

  const ToolSpec& ts = scene.tool;
  w.tool.shape.emplace(toolGeometryFrom(ts));
  w.tool.contact = contactFrom(ts.normal_modulus_GPa, ts.tangential_stiffness_ratio,
                               ts.damping_ratio, ts.friction_coefficient, g.thickness);
  // Start with the tool's foremost point (below the free surface) start_gap behind x = 0.
  // Along the outline's straight edges too: a negative rake face leans forward above the edge.
  double lead = -1e300;
  const std::vector<Vec2> outline = w.tool.shape->outline(48);
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2& a = outline[k];
    const Vec2& b = outline[(k + 1) % outline.size()];
    for (int s = 0; s <= 256; ++s) {
      const Vec2 v = a + (b - a) * (s / 256.0);
      if (v.y() <= g.depth_of_cut) lead = std::max(lead, v.x());
    }
  }
  g.tool_start_x = -scene.cut.start_gap_um * 1e-6 - lead;
  w.tool.position = Vec2(g.tool_start_x, g.machined_surface_y);
  w.tool.velocity = Vec2(g.cutting_speed, 0);
  w.tool.contour.reset(w.tool.shape->flankEnd(), w.tool.shape->rakeEnd(),
                       scene.probes.contour_bin_um * 1e-6);

  out.critical = criticalTimeStep(w, 6, scene.numerics.max_overlap_fraction);
  out.params.time_step = scene.numerics.time_step_safety_factor * out.critical.time_step;
  out.params.global_damping = scene.numerics.global_damping_per_us * 1e6;
  out.params.skin = scene.numerics.neighbour_skin_fraction * d;
  out.params.max_overlap_fraction = scene.numerics.max_overlap_fraction;
  out.params.sleep.enabled = scene.numerics.sleep_far_field;
  out.params.sleep.speed_threshold = scene.numerics.sleep_speed_threshold_m_per_s;
  out.params.sleep.wake_distance = scene.numerics.sleep_wake_distance_um * 1e-6;
  const double travel = g.cut_length - g.tool_start_x;
  out.total_steps = static_cast<long>(std::ceil(travel / (g.cutting_speed * out.params.time_step)));
  // An open boundary around what the cut needs (engine/integrator/outflow.h).
  out.params.outflow.enabled = true;
  out.params.outflow.domain = cuttingDomain(out);
  out.params.outflow.speed_bound = ejectionSpeedBound(w, g.cutting_speed);
  return out;
}

}  // namespace chipdem
