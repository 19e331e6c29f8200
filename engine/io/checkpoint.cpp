#include "engine/io/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "engine/io/hdf5_handles.h"

namespace chipdem {

using h5::Handle;

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) {
    h ^= p[k];
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t fnv1a(const std::string& text) { return fnv1a(text.data(), text.size()); }

std::string hex64(std::uint64_t v) {
  char s[20];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

namespace {

constexpr const char* kFormat = "chipdem-checkpoint";

// Visits every state array in one fixed order, for writing, reading and the checksum.
template <class F>
void forEachArray(World& w, SimulationState& s, RunLoopState& r, F&& f) {
  ParticleArrays& p = w.particles;
  f("particles/x", p.x); f("particles/y", p.y);
  f("particles/vx", p.vx); f("particles/vy", p.vy);
  f("particles/rotation", p.rotation); f("particles/omega", p.omega);
  f("particles/fx", p.fx); f("particles/fy", p.fy); f("particles/torque", p.torque);
  f("particles/damping_dissipated", p.damping_dissipated);
  f("particles/friction_dissipated", p.friction_dissipated);
  f("particles/bonds_broken", p.bonds_broken);
  f("particles/asleep", p.asleep);
  // Read by the next step's stress-based failure rules (0 when no bond type uses one).
  f("particles/fibre_plane_normal_stress", p.fibre_plane_normal_stress);
  f("particles/fibre_plane_shear_stress", p.fibre_plane_shear_stress);
  BondArrays& b = w.bonds;
  f("bonds/broken", b.broken);
  f("failures/bond", b.failed_bond); f("failures/mode", b.failed_mode); f("failures/time", b.failed_time);
  f("failures/axial_stress", b.failed_axial_stress); f("failures/bending_stress", b.failed_bending_stress);
  f("failures/damage", b.failed_damage); f("failures/tool_dx", b.failed_tool_dx);
  f("failures/tool_dy", b.failed_tool_dy);
  f("bonds/peak_failure_index", b.peak_failure_index);
  f("bonds/damage", b.damage); f("bonds/crush_damage", b.crush_damage);
  f("bonds/face_set", b.face_set);
  PairList& c = w.pairs;
  f("pairs/i", c.i); f("pairs/j", c.j); f("pairs/bond", c.bond); f("pairs/spring", c.spring);
  f("pairs/offset", c.offset); f("pairs/incidence", c.incidence);
  ToolState& t = w.tool;
  f("boundary/absorbed", w.boundary.absorbed);
  f("tool/spring", t.spring); f("tool/candidates", t.candidates);
  f("tool/contour/normal_impulse", t.contour.normal_impulse);
  f("tool/contour/tangential_impulse", t.contour.tangential_impulse);
  f("tool/contour/friction_work", t.contour.friction_work);
  f("simulation/x_at_build", s.x_at_build); f("simulation/y_at_build", s.y_at_build);
  f("run/series_cut_length_mm", r.series_cut_length_mm);
  f("run/series_F_c", r.series_F_c); f("run/series_F_t", r.series_F_t);
  f("run/frame_times", r.frame_times);
}

// Scalars, in one fixed order (stored as attributes of /state).
template <class F>
void forEachScalar(World& w, SimulationState& s, RunLoopState& r, F&& f) {
  ToolState& t = w.tool;
  double px = t.position.x(), py = t.position.y();
  double cx = t.position_at_candidates.x(), cy = t.position_at_candidates.y();
  f("tool_position_x", px); f("tool_position_y", py);
  f("tool_position_at_candidates_x", cx); f("tool_position_at_candidates_y", cy);
  f("contour_s_min", t.contour.s_min); f("contour_bin_width", t.contour.bin_width);
  f("time", s.time); f("steps", s.steps); f("list_builds", s.list_builds);
  f("fracture_mode_I", s.fracture.mode_I); f("fracture_mode_II", s.fracture.mode_II);
  f("fracture_crushing", s.fracture.crushing); f("fracture_released", s.fracture.released);
  f("tool_work", s.tool_work);
  f("external_work", s.external_work); f("tool_friction_dissipated", s.tool_friction_dissipated);
  f("tool_damping_dissipated", s.tool_damping_dissipated);
  f("active_particle_steps", s.active_particle_steps);
  OutflowAccount& o = s.outflow;
  f("outflow_discs", o.discs); f("outflow_mass", o.mass);
  f("outflow_momentum_x", o.momentum_x); f("outflow_momentum_y", o.momentum_y);
  f("outflow_energy", o.energy); f("outflow_fastest_speed", o.fastest_speed);
  f("outflow_fastest_disc", o.fastest_disc); f("outflow_fastest_step", o.fastest_step);
  f("acc_F_c", r.acc_F_c); f("acc_F_t", r.acc_F_t); f("acc_steps", r.acc_steps);
  f("last_F_c", r.last_F_c); f("last_F_t", r.last_F_t); f("balance_error", r.balance_error);
  f("frames", r.frames); f("samples", r.samples); f("wall_s", r.wall_s);
  t.position = Vec2(px, py);
  t.position_at_candidates = Vec2(cx, cy);
}

struct Checksum {
  std::uint64_t h = 1469598103934665603ull;
  template <class T, class Allocator>
  void operator()(const char* name, const std::vector<T, Allocator>& v) {
    h = fnv1a(name, std::char_traits<char>::length(name), h);
    const std::uint64_t n = v.size();
    h = fnv1a(&n, sizeof n, h);
    if (!v.empty()) h = fnv1a(v.data(), v.size() * sizeof(T), h);
  }
  template <class T>
  void scalar(const char* name, const T& v) {
    h = fnv1a(name, std::char_traits<char>::length(name), h);
    h = fnv1a(&v, sizeof v, h);
  }
};

std::uint64_t stateChecksum(World& w, SimulationState& s, RunLoopState& r) {
  Checksum c;
  forEachArray(w, s, r, [&](const char* n, auto& v) { c(n, v); });
  forEachScalar(w, s, r, [&](const char* n, auto& v) { c.scalar(n, v); });
  return c.h;
}

Handle openGroupPath(hid_t file, const std::string& path) {
  // Creates the intermediate groups of `path` (a dataset path) and returns its parent group.
  Handle g(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = path.find('/', pos);
    if (next == std::string::npos) return g;
    const std::string name = path.substr(pos, next - pos);
    Handle sub = H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0
                     ? Handle(h5::check(H5Gopen2(g, name.c_str(), H5P_DEFAULT), "open group " + name), H5Gclose)
                     : h5::createGroup(g, name);
    g = std::move(sub);
    pos = next + 1;
  }
}

std::string leaf(const std::string& path) { return path.substr(path.rfind('/') + 1); }

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw CheckpointError("checkpoint " + path + ": " + what);
}

Handle openCheckpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw CheckpointError("no checkpoint " + path + " (the run never wrote one, or it completed)");
  }
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) bad(path, "not a readable HDF5 file (truncated or corrupted)");
  return Handle(id, H5Fclose);
}

}  // namespace

void writeCheckpoint(const std::string& path, const CheckpointHeader& header, const World& world,
                     const SimulationState& sim, const RunLoopState& loop) {
  // The visitors take non-const references (they also serve reading); writing changes nothing.
  World& w = const_cast<World&>(world);
  SimulationState& s = const_cast<SimulationState&>(sim);
  RunLoopState& r = const_cast<RunLoopState&>(loop);
  const std::string tmp = path + ".tmp";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // Built in memory (HDF5 core driver) and written with plain POSIX calls: a full disk or an
  // I/O error then ends in a clean IoError, never in an HDF5 file that cannot be closed.
  std::vector<unsigned char> image;
  {
    Handle fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), "create file access properties"), H5Pclose);
    h5::check(H5Pset_fapl_core(fapl, 1 << 20, 0), "select the in-memory driver", tmp);
    const hid_t id = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, h5::fileCreation(), fapl);
    if (id < 0) throw h5::IoError("cannot create the checkpoint image for " + path);
    Handle file(id, H5Fclose);
    h5::writeAttribute(file, "format", std::string(kFormat));
    h5::writeAttribute(file, "format_version", header.format_version);
    h5::writeAttribute(file, "program_version", header.program_version);
    h5::writeAttribute(file, "scene_fnv1a", header.scene_hash);
    h5::writeAttribute(file, "step", sim.steps);
    h5::writeAttribute(file, "time_s", sim.time);
    {
      Handle scene = h5::createGroup(file, "scene");
      h5::writeString(scene, "resolved_toml", header.resolved_toml);
      h5::writeAttribute(scene, "source", header.scene_source);
      h5::writeAttribute(scene, "preset", header.preset);
    }
    forEachArray(w, s, r, [&](const char* name, auto& v) {
      Handle parent = openGroupPath(file, name);
      h5::writeDataset(parent, leaf(name), v);
    });
    {
      Handle state = h5::createGroup(file, "state");
      forEachScalar(w, s, r, [&](const char* name, auto& v) { h5::writeAttribute(state, name, v); });
    }
    h5::writeAttribute(file, "state_fnv1a", hex64(stateChecksum(w, s, r)));
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw h5::IoError("cannot build the checkpoint image");
    const ssize_t size = H5Fget_file_image(file, nullptr, 0);
    if (size <= 0) throw h5::IoError("cannot build the checkpoint image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file, image.data(), image.size()) != size)
      throw h5::IoError("cannot build the checkpoint image");
  }
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw h5::IoError("cannot create " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < image.size()) {
    const ssize_t n = ::write(fd, image.data() + done, image.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "short write";
      ::close(fd);
      ::unlink(tmp.c_str());
      throw h5::IoError("cannot write " + tmp + ": " + why + " (the previous checkpoint is kept)");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw h5::IoError("cannot write " + tmp + ": " + why + " (the previous checkpoint is kept)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw h5::IoError("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

CheckpointHeader readCheckpointHeader(const std::string& path) {
  Handle file = openCheckpoint(path);
  CheckpointHeader h;
  try {
    if (h5::readStringAttribute(file, "format") != kFormat) bad(path, "not a chipdem checkpoint");
    h.format_version = h5::readLongAttribute(file, "format_version");
    h.program_version = h5::readStringAttribute(file, "program_version");
    if (h.format_version != kCheckpointFormatVersion)
      bad(path, "checkpoint format " + std::to_string(h.format_version) + ", this chipdem reads " +
                    std::to_string(kCheckpointFormatVersion));
    if (h.program_version != CHIPDEM_VERSION)
      bad(path, "written by chipdem " + h.program_version + ", this is chipdem " CHIPDEM_VERSION +
                    std::string(" (a checkpoint resumes only with the version that wrote it)"));
    h.scene_hash = h5::readStringAttribute(file, "scene_fnv1a");
    h.step = h5::readLongAttribute(file, "step");
    h.time_s = h5::readDoubleAttribute(file, "time_s");
    Handle scene(h5::check(H5Gopen2(file, "scene", H5P_DEFAULT), "open group scene"), H5Gclose);
    h.resolved_toml = h5::readString(scene, "resolved_toml");
    h.scene_source = h5::readStringAttribute(scene, "source");
    h.preset = h5::readStringAttribute(scene, "preset");
  } catch (const h5::IoError& e) {
    bad(path, std::string("damaged (") + e.what() + ")");
  }
  if (hex64(fnv1a(h.resolved_toml)) != h.scene_hash)
    bad(path, "the stored scene does not match its hash (corrupted)");
  return h;
}

void readCheckpointState(const std::string& path, World& w, SimulationState& s,
                         RunLoopState& r) {
  Handle file = openCheckpoint(path);
  const std::size_t n = w.particles.size(), m = w.bonds.size();
  std::string stored_sum;
  try {
    stored_sum = h5::readStringAttribute(file, "state_fnv1a");
    forEachArray(w, s, r, [&](const char* name, auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      const std::string p(name);
      auto data = h5::readDataset<T>(file, p);
      const bool per_particle = p.rfind("particles/", 0) == 0 || p == "tool/spring" ||
                                p.rfind("simulation/", 0) == 0;
      if (per_particle && data.size() != n)
        bad(path, p + " has " + std::to_string(data.size()) + " entries, the scene has " +
                      std::to_string(n) + " particles (a checkpoint of another scene?)");
      if (p.rfind("bonds/", 0) == 0 && data.size() != m)
        bad(path, p + " has " + std::to_string(data.size()) + " entries, the scene has " +
                      std::to_string(m) + " bonds (a checkpoint of another scene?)");
      v.assign(data.begin(), data.end());
    });
    Handle state(h5::check(H5Gopen2(file, "state", H5P_DEFAULT), "open group state"), H5Gclose);
    forEachScalar(w, s, r, [&](const char* name, auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, double>) v = h5::readDoubleAttribute(state, name);
      else v = h5::readLongAttribute(state, name);
    });
  } catch (const h5::IoError& e) {
    bad(path, std::string("damaged (") + e.what() + ")");
  }
  if (hex64(stateChecksum(w, s, r)) != stored_sum)
    bad(path, "the state does not match its checksum (corrupted)");
  const PairList& c = w.pairs;
  if (c.j.size() != c.i.size() || c.bond.size() != c.i.size() || c.spring.size() != c.i.size() ||
      c.offset.size() != n + 1 || c.incidence.size() > 2 * c.i.size())
    bad(path, "inconsistent pair list");
  const BondArrays& b = w.bonds;
  for (const std::size_t size : {b.failed_mode.size(), b.failed_time.size(), b.failed_axial_stress.size(),
                                 b.failed_bending_stress.size(), b.failed_damage.size(), b.failed_tool_dx.size(), b.failed_tool_dy.size()})
    if (size != b.failed_bond.size()) bad(path, "inconsistent failure list");
  if (b.damage.size() != m || b.crush_damage.size() != m || b.face_set.size() != m ||
      b.peak_failure_index.size() != m)
    bad(path, "inconsistent bond damage");
  for (const auto k : b.failed_bond)
    if (k < 0 || static_cast<std::size_t>(k) >= m || !b.broken[k]) bad(path, "failed bond out of range or intact");
  const auto& ct = w.tool.contour;
  if (ct.tangential_impulse.size() != ct.normal_impulse.size() ||
      ct.friction_work.size() != ct.normal_impulse.size())
    bad(path, "inconsistent contour accumulator");
  for (const auto i : w.tool.candidates)
    if (i < 0 || static_cast<std::size_t>(i) >= n) bad(path, "tool candidate out of range");
}

}  // namespace chipdem
