#include "engine/io/run_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <utility>

#include "engine/world/bond_state.h"

namespace chipdem {

using h5::Handle;
using h5::writeAttribute;

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::Failed: return "failed";
  }
  return "?";
}

namespace {
const char* kSampleSeries[] = {"time_s", "cut_length_mm", "F_c_N_per_mm", "F_t_N_per_mm"};
const char* kEnergySeries[] = {"time_s", "kinetic_J_per_mm", "bond_J_per_mm", "contact_J_per_mm",
                               "damping_dissipated_J_per_mm", "friction_dissipated_J_per_mm",
                               "fracture_dissipated_J_per_mm", "fracture_mode_I_J_per_mm",
                               "fracture_mode_II_J_per_mm", "fracture_crushing_J_per_mm",
                               "fracture_released_J_per_mm", "tool_work_J_per_mm",
                               "outflow_J_per_mm", "boundary_spring_J_per_mm",
                               "boundary_absorbed_J_per_mm", "balance_error"};
}  // namespace

RunWriter::RunWriter(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors surface as IoError, not stderr dumps
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, h5::fileCreation(), h5::fileAccess());
  if (id < 0) throw h5::IoError("cannot create " + path + " (is the folder writable?)");
  file_ = Handle(id, H5Fclose);
}

namespace {

std::string frameNumber(long k) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%06ld", k);
  return digits;
}

std::string frameName(long k) { return "frames/" + frameNumber(k); }

std::string sceneOf(hid_t file) {
  Handle s(h5::check(H5Gopen2(file, "scene", H5P_DEFAULT), "open group scene"), H5Gclose);
  return h5::readString(s, "resolved_toml");
}

// The series that grow by one value per sample: (group, dataset).
std::vector<std::pair<std::string, std::string>> sampleSeries() {
  std::vector<std::pair<std::string, std::string>> series;
  for (const char* name : kSampleSeries) series.emplace_back("forces", name);
  for (const char* name : kEnergySeries) series.emplace_back("energy", name);
  for (const char* name : {"time_s", "position_x_m", "position_y_m"}) series.emplace_back("tool", name);
  return series;
}

// Whether `file` holds everything the checkpoint counts (its scene, samples and frames).
void checkResumable(hid_t file, const std::string& path, const RunWriter::Resume& r) {
  if (sceneOf(file) != r.resolved_toml)
    throw SceneMismatch(path + " holds another scene than the checkpoint (copied from another run folder?)");
  for (const auto& [group, name] : sampleSeries()) {
    Handle g(h5::check(H5Gopen2(file, group.c_str(), H5P_DEFAULT), "open group " + group), H5Gclose);
    const hsize_t have = h5::datasetLength(g, name);
    if (have < static_cast<hsize_t>(r.samples))
      throw h5::IoError(path + ": /" + group + "/" + name + " holds " + std::to_string(have) +
                        " samples, the checkpoint counts " + std::to_string(r.samples));
  }
  for (long k = 0; k < r.frames; ++k)
    if (!h5::exists(file, frameName(k)))
      throw h5::IoError(path + ": frame " + std::to_string(k) + " written before the checkpoint is missing");
}

// What `from` held when the checkpoint was written, into the new file `to`: everything but the
// end-of-run groups (/summary, /bonds, /tool/contour), the samples after the checkpoint's and
// the frames after its. The frames and groups written after the checkpoint are never opened;
// the series are copied whole and then cut to the checkpoint's length (a series damaged past
// that point still refuses the resume, naming run.h5).
void copyUpToCheckpoint(hid_t from, hid_t to, const RunWriter::Resume& r) {
  {
    Handle src_root(h5::check(H5Gopen2(from, "/", H5P_DEFAULT), "open the root group"), H5Gclose);
    Handle dst_root(h5::check(H5Gopen2(to, "/", H5P_DEFAULT), "open the root group"), H5Gclose);
    h5::copyAttributes(src_root, dst_root);
  }
  for (const std::string& name : h5::linkNames(from)) {
    if (name == "summary" || name == "bonds" || name == "failures" || name == "frames") continue;
    if (name != "tool") {
      h5::copyObject(from, name, to);
      continue;
    }
    Handle src(h5::check(H5Gopen2(from, "tool", H5P_DEFAULT), "open group tool"), H5Gclose);
    Handle dst = h5::createGroup(to, "tool");
    h5::copyAttributes(src, dst);
    for (const std::string& child : h5::linkNames(src))
      if (child != "contour") h5::copyObject(src, child, dst);
  }
  for (const auto& [group, name] : sampleSeries()) {
    Handle g(h5::check(H5Gopen2(to, group.c_str(), H5P_DEFAULT), "open group " + group), H5Gclose);
    h5::setLength(g, name, static_cast<std::size_t>(r.samples));
  }
  Handle src(h5::check(H5Gopen2(from, "frames", H5P_DEFAULT), "open group frames"), H5Gclose);
  Handle dst = h5::createGroup(to, "frames");
  h5::copyAttributes(src, dst, {"count"});
  writeAttribute(dst, "count", r.frames);
  for (long k = 0; k < r.frames; ++k) h5::copyObject(from, frameName(k), to);
}

}  // namespace

// The file is rebuilt beside the old one and then takes its place: a kill -9 can leave objects
// written after the checkpoint half on disk (a frame's link without its header), which HDF5
// can neither delete nor skip in place.
RunWriter::RunWriter(const std::string& path, const Resume& r) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  per_mm_ = 1e-3 / r.thickness_m;
  const std::string rebuilt = path + ".resume.tmp";
  {
    const hid_t old_id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (old_id < 0) throw h5::IoError("cannot open " + path + " (missing or damaged)");
    Handle old(old_id, H5Fclose);
    // Check everything first: a refused resume leaves the file as it was.
    checkResumable(old, path, r);
    const hid_t new_id = H5Fcreate(rebuilt.c_str(), H5F_ACC_TRUNC, h5::fileCreation(), h5::fileAccess());
    if (new_id < 0) throw h5::IoError("cannot create " + rebuilt + " (is the folder writable?)");
    Handle fresh(new_id, H5Fclose);
    try {
      copyUpToCheckpoint(old, fresh, r);
      if (H5Fflush(fresh, H5F_SCOPE_GLOBAL) < 0) throw h5::IoError("cannot write " + rebuilt + " (disk full?)");
    } catch (...) {
      fresh.reset();
      std::remove(rebuilt.c_str());
      throw;
    }
  }
  if (std::rename(rebuilt.c_str(), path.c_str()) != 0) {
    std::remove(rebuilt.c_str());
    throw h5::IoError("cannot replace " + path + " with " + rebuilt + " (is the folder writable?)");
  }
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, h5::fileAccess());
  if (id < 0) throw h5::IoError("cannot open " + path + " for appending");
  file_ = Handle(id, H5Fclose);
  frames_ = r.frames;
  samples_ = r.samples;
  frame_times_ = r.frame_times;
}

std::string RunWriter::storedScene() const { return sceneOf(file_); }

void RunWriter::writeStatic(const SceneRecord& scene, const CuttingSetup& setup,
                            const SceneSpec& spec) {
  const CuttingGeometry& g = setup.geometry;
  per_mm_ = 1e-3 / g.thickness;
  writeAttribute(file_, "format", std::string("chipdem-run"));
  writeAttribute(file_, "format_version", kRunFormatVersion);
  writeAttribute(file_, "program_version", std::string(CHIPDEM_VERSION));
  {
    Handle s = h5::createGroup(file_, "scene");
    h5::writeString(s, "resolved_toml", scene.resolved_toml);
    writeAttribute(s, "source", scene.source);
    writeAttribute(s, "preset", scene.preset);
  }
  {
    Handle geo = h5::createGroup(file_, "geometry");
    writeAttribute(geo, "workpiece_width_m", g.workpiece_width);
    writeAttribute(geo, "workpiece_height_m", g.workpiece_height);
    writeAttribute(geo, "thickness_m", g.thickness);
    writeAttribute(geo, "floor_behind_m", spec.specimen.margin_behind_mm * 1e-3);
    writeAttribute(geo, "machined_surface_y_m", g.machined_surface_y);
    writeAttribute(geo, "depth_of_cut_m", g.depth_of_cut);
    writeAttribute(geo, "cut_length_m", g.cut_length);
    writeAttribute(geo, "disc_diameter_m", g.disc_diameter);
    writeAttribute(geo, "fibre_orientation_deg", spec.specimen.fibre_orientation_deg);
    writeAttribute(geo, "rake_angle_deg", spec.tool.rake_angle_deg);
    writeAttribute(geo, "clearance_angle_deg", spec.tool.clearance_angle_deg);
    writeAttribute(geo, "edge_radius_m", spec.tool.edge_radius_um * 1e-6);
    writeAttribute(geo, "cutting_speed_m_per_s", g.cutting_speed);
    writeAttribute(geo, "time_step_s", setup.params.time_step);
  }
  const ParticleArrays& p = setup.world.particles;
  {
    Handle grp = h5::createGroup(file_, "particles");
    h5::writeDataset(grp, "radius_m", p.radius);
    h5::writeDataset(grp, "kind", p.kind);
    h5::writeDataset(grp, "clamped", p.clamped);
    std::vector<double> xy(2 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i) { xy[2 * i] = p.x[i]; xy[2 * i + 1] = p.y[i]; }
    h5::writeDataset(grp, "initial_position_m", xy, 2);
  }
  {
    Handle tool = h5::createGroup(file_, "tool");
    std::vector<double> outline;
    for (const Vec2& v : setup.world.tool.shape->outline(32)) {
      outline.push_back(v.x());
      outline.push_back(v.y());
    }
    h5::writeDataset(tool, "outline_m", outline, 2);
    h5::createExtendible(tool, "time_s");
    h5::createExtendible(tool, "position_x_m");
    h5::createExtendible(tool, "position_y_m");
  }
  {
    Handle forces = h5::createGroup(file_, "forces");
    for (const char* name : kSampleSeries) h5::createExtendible(forces, name);
    Handle energy = h5::createGroup(file_, "energy");
    for (const char* name : kEnergySeries) h5::createExtendible(energy, name);
    Handle frames = h5::createGroup(file_, "frames");
    writeAttribute(frames, "count", 0L);
  }
  flush();
}

void RunWriter::addSample(const SampleRecord& s) {
  pending_.push_back(s);
  ++samples_;
}

void RunWriter::flushSamples() {
  if (pending_.empty()) return;
  auto column = [&](auto get) {
    std::vector<double> v;
    v.reserve(pending_.size());
    for (const SampleRecord& s : pending_) v.push_back(get(s));
    return v;
  };
  const double k = per_mm_;
  Handle forces(H5Gopen2(file_, "forces", H5P_DEFAULT), H5Gclose);
  h5::appendDoubles(forces, "time_s", column([](auto& s) { return s.time_s; }));
  h5::appendDoubles(forces, "cut_length_mm", column([](auto& s) { return s.cut_length_mm; }));
  h5::appendDoubles(forces, "F_c_N_per_mm", column([](auto& s) { return s.F_c_N_per_mm; }));
  h5::appendDoubles(forces, "F_t_N_per_mm", column([](auto& s) { return s.F_t_N_per_mm; }));
  Handle tool(H5Gopen2(file_, "tool", H5P_DEFAULT), H5Gclose);
  h5::appendDoubles(tool, "time_s", column([](auto& s) { return s.time_s; }));
  h5::appendDoubles(tool, "position_x_m", column([](auto& s) { return s.tool_position.x(); }));
  h5::appendDoubles(tool, "position_y_m", column([](auto& s) { return s.tool_position.y(); }));
  Handle e(H5Gopen2(file_, "energy", H5P_DEFAULT), H5Gclose);
  h5::appendDoubles(e, "time_s", column([](auto& s) { return s.time_s; }));
  h5::appendDoubles(e, "kinetic_J_per_mm", column([&](auto& s) { return k * s.energy.kinetic; }));
  h5::appendDoubles(e, "bond_J_per_mm", column([&](auto& s) { return k * s.energy.bond; }));
  h5::appendDoubles(e, "contact_J_per_mm", column([&](auto& s) { return k * s.energy.contact; }));
  h5::appendDoubles(e, "damping_dissipated_J_per_mm",
                    column([&](auto& s) { return k * s.energy.damping_dissipated; }));
  h5::appendDoubles(e, "friction_dissipated_J_per_mm",
                    column([&](auto& s) { return k * s.energy.friction_dissipated; }));
  h5::appendDoubles(e, "fracture_dissipated_J_per_mm",
                    column([&](auto& s) { return k * s.energy.fracture_dissipated; }));
  h5::appendDoubles(e, "fracture_mode_I_J_per_mm", column([&](auto& s) { return k * s.energy.fracture.mode_I; }));
  h5::appendDoubles(e, "fracture_mode_II_J_per_mm", column([&](auto& s) { return k * s.energy.fracture.mode_II; }));
  h5::appendDoubles(e, "fracture_crushing_J_per_mm",
                    column([&](auto& s) { return k * s.energy.fracture.crushing; }));
  h5::appendDoubles(e, "fracture_released_J_per_mm",
                    column([&](auto& s) { return k * s.energy.fracture.released; }));
  h5::appendDoubles(e, "tool_work_J_per_mm", column([&](auto& s) { return k * s.energy.tool_work; }));
  h5::appendDoubles(e, "outflow_J_per_mm", column([&](auto& s) { return k * s.energy.outflow; }));
  h5::appendDoubles(e, "boundary_spring_J_per_mm", column([&](auto& s) { return k * s.energy.boundary_spring; }));
  h5::appendDoubles(e, "boundary_absorbed_J_per_mm", column([&](auto& s) { return k * s.energy.boundary_absorbed; }));
  h5::appendDoubles(e, "balance_error", column([](auto& s) { return s.balance_error; }));
  pending_.clear();
}

void RunWriter::writeFrame(const World& w, double time_s, long step, double cut_length_m,
                           double F_c, double F_t) {
  const ParticleArrays& p = w.particles;
  const std::size_t n = p.size();
  Handle g = h5::createGroup(file_, frameName(frames_));
  writeAttribute(g, "time_s", time_s);
  writeAttribute(g, "step", step);
  writeAttribute(g, "cut_length_m", cut_length_m);
  writeAttribute(g, "F_c_N_per_mm", F_c);
  writeAttribute(g, "F_t_N_per_mm", F_t);
  writeAttribute(g, "tool_position_m", std::vector<double>{w.tool.position.x(), w.tool.position.y()});
  std::vector<double> xy(2 * n);
  std::vector<float> vel(2 * n), damage(n), stress(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    xy[2 * i] = p.x[i];
    xy[2 * i + 1] = p.y[i];
    vel[2 * i] = static_cast<float>(p.vx[i]);
    vel[2 * i + 1] = static_cast<float>(p.vy[i]);
    damage[i] = p.bonds_initial[i] ? float(p.bonds_broken[i]) / float(p.bonds_initial[i]) : 0.0f;
    double s = 0;
    for (std::int32_t e = w.bond_offset[i]; e < w.bond_offset[i + 1]; ++e) {
      const std::int32_t b = w.bond_incidence[e] >> 1;
      // The bond phase's value of the last step (bond_state.h): not stored per bond.
      if (!w.bonds.broken[b]) s = std::max(s, evaluateBond(w, b).max_normal_stress);
    }
    stress[i] = static_cast<float>(s * 1e-6);
  }
  h5::writeDataset(g, "position_m", xy, 2);
  h5::writeDataset(g, "rotation_rad", p.rotation);
  h5::writeDataset(g, "velocity_m_per_s", vel, 2);
  h5::writeDataset(g, "damage", damage);
  h5::writeDataset(g, "stress_MPa", stress);
  ++frames_;
  frame_times_.push_back(time_s);
  {
    Handle frames(H5Gopen2(file_, "frames", H5P_DEFAULT), H5Gclose);
    H5Adelete(frames, "count");
    writeAttribute(frames, "count", frames_);
  }
  flush();
}

void RunWriter::writeBonds(const BondArrays& b) {
  Handle g = h5::createGroup(file_, "bonds");
  h5::writeDataset(g, "i", b.i);
  h5::writeDataset(g, "j", b.j);
  h5::writeDataset(g, "type", b.type);
  // Per bond, from the failures: NaN and 0 (intact) for the bonds that hold.
  std::vector<double> broken_time(b.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<std::uint8_t> mode(b.size(), 0);
  for (std::size_t e = 0; e < b.failed_bond.size(); ++e) {
    broken_time[b.failed_bond[e]] = b.failed_time[e];
    mode[b.failed_bond[e]] = b.failed_mode[e];
  }
  h5::writeDataset(g, "broken_time_s", broken_time);
  h5::writeDataset(g, "failure_mode", mode);
  writeFailures(b);
}

// The failure census, one row per failure in the order they happened (outflow cuts included,
// as mode 4).
void RunWriter::writeFailures(const BondArrays& b) {
  Handle g = h5::createGroup(file_, "failures");
  const std::size_t n = b.failed_bond.size();
  std::vector<std::uint8_t> type(n);
  std::vector<double> axial(n), bending(n), dx(n), dy(n), distance(n);
  for (std::size_t e = 0; e < n; ++e) {
    type[e] = b.type[b.failed_bond[e]];
    axial[e] = b.failed_axial_stress[e] * 1e-6;
    bending[e] = b.failed_bending_stress[e] * 1e-6;
    dx[e] = b.failed_tool_dx[e] * 1e6;
    dy[e] = b.failed_tool_dy[e] * 1e6;
    distance[e] = std::hypot(dx[e], dy[e]);
  }
  h5::writeDataset(g, "time_s", b.failed_time);
  h5::writeDataset(g, "bond", b.failed_bond);
  h5::writeDataset(g, "bond_type", type);
  h5::writeDataset(g, "mode", b.failed_mode);
  h5::writeDataset(g, "axial_stress_MPa", axial);
  h5::writeDataset(g, "bending_stress_MPa", bending);
  h5::writeDataset(g, "damage", b.failed_damage);
  h5::writeDataset(g, "tool_dx_um", dx);
  h5::writeDataset(g, "tool_dy_um", dy);
  h5::writeDataset(g, "tool_distance_um", distance);
}

void RunWriter::writeContour(const ContourAccumulator& c, double duration_s, double thickness_m) {
  Handle tool(H5Gopen2(file_, "tool", H5P_DEFAULT), H5Gclose);
  Handle g = h5::createGroup(tool, "contour");
  std::vector<double> s, pressure, shear, abrasion;
  const double area = c.bin_width * thickness_m;
  for (std::size_t k = 0; k < c.bins(); ++k) {
    s.push_back(c.binCentre(k));
    const double t = duration_s > 0 ? duration_s : 1;
    pressure.push_back(c.normal_impulse[k] / t / area * 1e-6);
    shear.push_back(c.tangential_impulse[k] / t / area * 1e-6);
    abrasion.push_back(c.friction_work[k] / area);
  }
  h5::writeDataset(g, "s_m", s);
  h5::writeDataset(g, "normal_pressure_MPa", pressure);
  h5::writeDataset(g, "shear_stress_MPa", shear);
  h5::writeDataset(g, "abrasion_index_J_per_m2", abrasion);
}

void RunWriter::writeSummary(const RunSummary& r) {
  flushSamples();
  Handle g = h5::createGroup(file_, "summary");
  writeAttribute(g, "status", std::string(runStatusName(r.status)));
  writeAttribute(g, "message", r.message);
  writeAttribute(g, "mean_F_c_N_per_mm", r.mean_F_c_N_per_mm);
  writeAttribute(g, "std_F_c_N_per_mm", r.std_F_c_N_per_mm);
  writeAttribute(g, "mean_F_t_N_per_mm", r.mean_F_t_N_per_mm);
  writeAttribute(g, "std_F_t_N_per_mm", r.std_F_t_N_per_mm);
  writeAttribute(g, "steady_samples", r.steady_samples);
  writeAttribute(g, "steady_window_from_mm", r.steady_window_from_mm);
  writeAttribute(g, "steady_window_to_mm", r.steady_window_to_mm);
  writeAttribute(g, "sem_F_c_N_per_mm", r.sem_F_c_N_per_mm);
  writeAttribute(g, "sem_F_t_N_per_mm", r.sem_F_t_N_per_mm);
  writeAttribute(g, "force_sem_share", r.force_sem_share);
  writeAttribute(g, "stop_reason", r.stop_reason);
  writeAttribute(g, "bonds_broken", r.bonds_broken);
  writeAttribute(g, "bonds_broken_fibre", r.bonds_broken_fibre);
  writeAttribute(g, "bonds_broken_matrix", r.bonds_broken_matrix);
  writeAttribute(g, "bonds_broken_interface", r.bonds_broken_interface);
  writeAttribute(g, "bonds_broken_tensile", r.bonds_broken_tensile);
  writeAttribute(g, "bonds_broken_shear", r.bonds_broken_shear);
  writeAttribute(g, "bonds_broken_compressive", r.bonds_broken_compressive);
  writeAttribute(g, "bonds_broken_undamaged", r.bonds_broken_undamaged);
  writeAttribute(g, "bonds_broken_near_tool_share", r.bonds_broken_near_tool_share);
  writeAttribute(g, "fracture_mode_I_J_per_mm", r.fracture_mode_I_J_per_mm);
  writeAttribute(g, "fracture_mode_II_J_per_mm", r.fracture_mode_II_J_per_mm);
  writeAttribute(g, "fracture_crushing_J_per_mm", r.fracture_crushing_J_per_mm);
  writeAttribute(g, "fracture_released_J_per_mm", r.fracture_released_J_per_mm);
  writeAttribute(g, "boundary_absorbed_J_per_mm", r.boundary_absorbed_J_per_mm);
  writeAttribute(g, "particles", r.particles);
  writeAttribute(g, "bonds", r.bonds);
  writeAttribute(g, "steps", r.steps);
  writeAttribute(g, "active_particle_steps", r.active_particle_steps);
  writeAttribute(g, "time_step_s", r.time_step_s);
  writeAttribute(g, "simulated_time_s", r.simulated_time_s);
  writeAttribute(g, "wall_time_s", r.wall_time_s);
  writeAttribute(g, "particle_steps_per_s", r.particle_steps_per_s);
  writeAttribute(g, "energy_balance_error", r.energy_balance_error);
  writeAttribute(g, "mass_scaling_factor", r.mass_scaling_factor);
  writeAttribute(g, "chip_particles", r.chip_particles);
  writeAttribute(g, "max_threads", r.max_threads);
  writeAttribute(g, "all_threads_step_share", r.all_threads_step_share);
  writeAttribute(g, "discs_outflow", r.discs_outflow);
  writeAttribute(g, "outflow_mass_kg_per_mm", r.outflow_mass_kg_per_mm);
  writeAttribute(g, "outflow_momentum_N_s_per_mm",
                 std::vector<double>(r.outflow_momentum_N_s_per_mm.begin(), r.outflow_momentum_N_s_per_mm.end()));
  writeAttribute(g, "outflow_energy_J_per_mm", r.outflow_energy_J_per_mm);
  writeAttribute(g, "fastest_outflow_m_per_s", r.fastest_outflow_m_per_s);
  writeAttribute(g, "outflow_speed_bound_m_per_s", r.outflow_speed_bound_m_per_s);
  flush();
}

void RunWriter::flush() {
  flushSamples();
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0)
    throw h5::IoError("cannot write " + path_ + " (disk full?); what was flushed before stays readable");
}

void writeXdmf(const std::string& xdmf_path, const std::string& h5_name, long n,
               const std::vector<double>& times) {
  const std::string tmp = xdmf_path + ".tmp";
  {
    std::ofstream x(tmp);
    x << std::setprecision(17);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times.size(); ++k) {
      const std::string frame = frameNumber(static_cast<long>(k));
      const std::string base = h5_name + ":/frames/" + frame + "/";
      auto item = [&](const char* ds, int cols, const char* prec, const char* type = "Float") {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << n << (cols > 1 ? " " + std::to_string(cols) : "")
          << "\" NumberType=\"" << type << "\" Precision=\"" << prec
          << "\" Format=\"HDF\">" << base << ds << "</DataItem>";
        return s.str();
      };
      x << "   <Grid Name=\"frame_" << frame << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times[k] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "    <Geometry GeometryType=\"XY\">" << item("position_m", 2, "8") << "</Geometry>\n";
      const char* scalars[][2] = {{"rotation_rad", "8"}, {"damage", "4"}, {"stress_MPa", "4"}};
      for (auto& sc : scalars)
        x << "    <Attribute Name=\"" << sc[0] << "\" AttributeType=\"Scalar\" Center=\"Node\">"
          << item(sc[0], 1, sc[1]) << "</Attribute>\n";
      x << "    <Attribute Name=\"radius_m\" AttributeType=\"Scalar\" Center=\"Node\">"
        << "<DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
        << h5_name << ":/particles/radius_m</DataItem></Attribute>\n";
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::rename(tmp.c_str(), xdmf_path.c_str());
}

}  // namespace chipdem
