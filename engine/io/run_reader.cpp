#include "engine/io/run_reader.h"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "engine/io/run_folder_lock.h"

namespace chipdem::io {

RunFileError::RunFileError(std::string path, std::string object, const std::string& what)
    : std::runtime_error(path + (object.empty() ? "" : ": " + object) + ": " + what),
      path_(std::move(path)),
      object_(std::move(object)) {}

namespace {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// HDF5 prints its error stack to stderr by default; the reader reports its own errors instead.
struct SilenceHdf5Errors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  SilenceHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~SilenceHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

// 1 present, 0 absent, -1 HDF5 could not tell (damaged metadata: a checksum that does not
// match, an index that does not parse).
int linkExists(hid_t loc, const std::string& name) {
  // Check every component so that "a/b" does not fail when "a" is missing.
  std::size_t pos = 0;
  if (!name.empty() && name[0] == '/') pos = 1;
  while (true) {
    std::size_t next = name.find('/', pos);
    std::string prefix = name.substr(0, next);
    if (!prefix.empty() && prefix != "/") {
      const htri_t e = H5Lexists(loc, prefix.c_str(), H5P_DEFAULT);
      if (e < 0) return -1;
      if (e == 0) return 0;
    }
    if (next == std::string::npos) return 1;
    pos = next + 1;
  }
}

// Whether a dataset's chunks carry Fletcher32 checksums (files of format_version 2).
bool hasChecksum(hid_t dset) {
  const hid_t dcpl = H5Dget_create_plist(dset);
  if (dcpl < 0) return false;
  unsigned flags = 0;
  std::size_t n = 0;
  char name[16];
  const bool has = H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n, nullptr,
                                        sizeof name, name, nullptr) >= 0;
  H5Pclose(dcpl);
  return has;
}

constexpr const char* kDamagedMetadata =
    "damaged: HDF5 cannot read its metadata (a checksum does not match, or an index is corrupt)";

}  // namespace

struct RunReader::Impl {
  std::string path;
  Handle file;

  [[noreturn]] void fail(const std::string& object, const std::string& what) const {
    throw RunFileError(path, object, what);
  }

  bool exists(const std::string& name) const {
    const int e = linkExists(file.get(), name);
    if (e < 0) fail(name, kDamagedMetadata);
    return e > 0;
  }

  Handle openDataset(const std::string& name) const {
    if (!exists(name)) fail(name, "dataset missing");
    Handle d(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(name, "cannot open dataset (damaged: its header does not read)");
    return d;
  }

  [[noreturn]] void failRead(hid_t dset, const std::string& name) const {
    if (hasChecksum(dset))
      fail(name, "damaged: its data does not match its Fletcher32 checksum (or does not decode)");
    fail(name, "cannot read dataset (damaged?)");
  }

  std::vector<hsize_t> dims(hid_t dset, const std::string& name) const {
    Handle space(H5Dget_space(dset), H5Sclose);
    int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(name, "cannot read dataspace");
    std::vector<hsize_t> d(static_cast<std::size_t>(rank));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
    return d;
  }

  // Reads a dataset of shape [n] (columns == 0) or [n, columns] into a flat vector of T,
  // converting from the stored type to `memType`.
  template <class T>
  std::vector<T> readArray(const std::string& name, hid_t memType, std::size_t columns,
                           std::size_t expectedRows = static_cast<std::size_t>(-1)) const {
    Handle d = openDataset(name);
    std::vector<hsize_t> shape = dims(d.get(), name);
    std::size_t wantRank = columns == 0 ? 1 : 2;
    if (shape.size() != wantRank || (columns != 0 && shape[1] != columns)) {
      std::string want = columns == 0 ? "[N]" : "[N," + std::to_string(columns) + "]";
      fail(name, "unexpected shape (expected " + want + ")");
    }
    std::size_t rows = static_cast<std::size_t>(shape[0]);
    if (expectedRows != static_cast<std::size_t>(-1) && rows != expectedRows)
      fail(name, "has " + std::to_string(rows) + " rows, expected " + std::to_string(expectedRows));
    Handle ftype(H5Dget_type(d.get()), H5Tclose);
    const H5T_class_t type_class = H5Tget_class(ftype.get());
    if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) fail(name, "not a numeric dataset");
    // chipdem writes every value it declares: a shape larger than what the file stores is a
    // damaged header (and would ask for memory the file never held).
    const double needed = double(rows) * double(columns == 0 ? 1 : columns) * double(H5Tget_size(ftype.get()));
    const double stored = double(H5Dget_storage_size(d.get()));
    if (needed > stored)
      fail(name, "damaged: its shape needs " + std::to_string(static_cast<unsigned long long>(needed)) +
                     " bytes, the file stores " + std::to_string(static_cast<unsigned long long>(stored)));
    std::vector<T> out(rows * (columns == 0 ? 1 : columns));
    if (!out.empty() &&
        H5Dread(d.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      failRead(d.get(), name);
    return out;
  }

  std::vector<Vec2d> readVec2d(const std::string& name, std::size_t expectedRows = -1) const {
    auto flat = readArray<double>(name, H5T_NATIVE_DOUBLE, 2, expectedRows);
    std::vector<Vec2d> out(flat.size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {flat[2 * i], flat[2 * i + 1]};
    return out;
  }

  Handle openAttr(hid_t obj, const std::string& objName, const std::string& attr) const {
    const htri_t e = H5Aexists(obj, attr.c_str());
    if (e < 0) fail(objName + "@" + attr, kDamagedMetadata);
    if (e == 0) fail(objName + "@" + attr, "attribute missing");
    Handle a(H5Aopen(obj, attr.c_str(), H5P_DEFAULT), H5Aclose);
    if (!a.valid()) fail(objName + "@" + attr, "cannot open attribute");
    return a;
  }

  template <class T>
  std::vector<T> readAttrArray(hid_t obj, const std::string& objName, const std::string& attr,
                               hid_t memType) const {
    Handle a = openAttr(obj, objName, attr);
    Handle space(H5Aget_space(a.get()), H5Sclose);
    hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 1) fail(objName + "@" + attr, "empty attribute");
    std::vector<T> out(static_cast<std::size_t>(n));
    if (H5Aread(a.get(), memType, out.data()) < 0)
      fail(objName + "@" + attr, "cannot read attribute (wrong type?)");
    return out;
  }

  double attrDouble(hid_t obj, const std::string& objName, const std::string& attr) const {
    return readAttrArray<double>(obj, objName, attr, H5T_NATIVE_DOUBLE).front();
  }
  std::int64_t attrInt(hid_t obj, const std::string& objName, const std::string& attr) const {
    return readAttrArray<long long>(obj, objName, attr, H5T_NATIVE_LLONG).front();
  }
  bool hasAttr(hid_t obj, const std::string& attr) const {
    const htri_t e = H5Aexists(obj, attr.c_str());
    if (e < 0) {
      char where[256] = "";
      H5Iget_name(obj, where, sizeof where);
      fail(std::string(where) + "@" + attr, kDamagedMetadata);
    }
    return e > 0;
  }

  // Reads a string attribute stored either as variable- or fixed-length string.
  std::string attrString(hid_t obj, const std::string& objName, const std::string& attr) const {
    Handle a = openAttr(obj, objName, attr);
    Handle ftype(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING) fail(objName + "@" + attr, "not a string");
    // One string: HDF5 reads every element into the buffer, which holds one.
    Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(objName + "@" + attr, "not a single string");
    return readString(ftype.get(), [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); },
                      objName + "@" + attr);
  }

  template <class ReadFn>
  std::string readString(hid_t ftype, ReadFn read, const std::string& what) const {
    if (H5Tis_variable_str(ftype) > 0) {
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mem.get(), H5T_VARIABLE);
      H5Tset_cset(mem.get(), H5Tget_cset(ftype));
      char* s = nullptr;
      if (read(mem.get(), &s) < 0) fail(what, "cannot read string");
      std::string out = s ? s : "";
      H5free_memory(s);
      return out;
    }
    std::size_t size = H5Tget_size(ftype);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), size + 1);
    H5Tset_strpad(mem.get(), H5T_STR_NULLTERM);
    H5Tset_cset(mem.get(), H5Tget_cset(ftype));  // HDF5 will not convert between char sets
    std::vector<char> buf(size + 1, '\0');
    if (read(mem.get(), buf.data()) < 0) fail(what, "cannot read string");
    return std::string(buf.data());
  }

  std::string datasetString(const std::string& name) const {
    Handle d = openDataset(name);
    Handle ftype(H5Dget_type(d.get()), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING) fail(name, "not a string dataset");
    Handle space(H5Dget_space(d.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(name, "not a single string");
    return readString(
        ftype.get(),
        [&](hid_t mem, void* buf) { return H5Dread(d.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
        name);
  }

  Handle openGroup(const std::string& name) const {
    if (!exists(name)) fail(name, "group missing");
    Handle g(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(name, "cannot open group (damaged: its header does not read)");
    return g;
  }
};

std::string RunReader::frameGroupName(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/frames/%06d", k);
  return buf;
}

namespace {
// Why an HDF5 file does not open: a run still writing it holds its folder's lock (and HDF5's
// own lock on the file), or it is damaged.
std::string openFailure(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  if (const std::optional<long> holder = runFolderLockHolder(dir.empty() ? "." : dir))
    return "the run is still being written (locked by " +
           (*holder > 0 ? "chipdem process " + std::to_string(*holder) : std::string("a chipdem process")) +
           ", " + runFolderLockPath(dir.empty() ? "." : dir) + "); read it when that run has ended";
  return "cannot open HDF5 file (damaged?)";
}
}  // namespace

RunReader::RunReader(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  SilenceHdf5Errors quiet;
  impl_->path = path;
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw RunFileError(path, "", "cannot open file (missing or unreadable)");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw RunFileError(path, "", "not an HDF5 file (expected a chipdem run.h5)");
  impl_->file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!impl_->file.valid()) throw RunFileError(path, "", openFailure(path));
  readStatic();
}

RunReader::RunReader(const std::string& name, const std::vector<unsigned char>& image)
    : path_(name), impl_(std::make_unique<Impl>()) {
  SilenceHdf5Errors quiet;
  impl_->path = name;
  if (image.size() < 8 || std::memcmp(image.data(), "\211HDF\r\n\032\n", 8) != 0)
    throw RunFileError(name, "", "not an HDF5 file (expected a chipdem run.h5)");
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid() || H5Pset_fapl_core(fapl.get(), 1 << 16, 0) < 0 ||
      H5Pset_file_image(fapl.get(), const_cast<unsigned char*>(image.data()), image.size()) < 0)
    throw RunFileError(name, "", "cannot open the file's image");
  impl_->file = Handle(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!impl_->file.valid()) throw RunFileError(name, "", "cannot open HDF5 file (damaged?)");
  readStatic();
}

void RunReader::readStatic() {
  const std::string& path = path_;
  hid_t f = impl_->file.get();
  if (!impl_->hasAttr(f, "format"))
    throw RunFileError(path, "/@format",
                       "not a chipdem run file (root attribute `format` missing)");
  std::string format = impl_->attrString(f, "/", "format");
  if (format != "chipdem-run")
    throw RunFileError(path, "/@format",
                       "not a chipdem run file (format is \"" + format + "\", expected \"chipdem-run\")");
  static_.path = path;
  static_.format_version = static_cast<int>(impl_->attrInt(f, "/", "format_version"));
  // 2 is 1's layout with checksummed metadata and chunks (docs/run-h5-format.md).
  if (static_.format_version != 1 && static_.format_version != 2)
    throw RunFileError(path, "/@format_version",
                       "unsupported format_version " + std::to_string(static_.format_version) +
                           " (this reader knows 1 and 2)");
  if (impl_->hasAttr(f, "program_version"))
    static_.program_version = impl_->attrString(f, "/", "program_version");

  if (impl_->exists("/scene")) {
    Handle scene = impl_->openGroup("/scene");
    if (impl_->hasAttr(scene.get(), "source"))
      static_.scene_source = impl_->attrString(scene.get(), "/scene", "source");
    if (impl_->hasAttr(scene.get(), "preset"))
      static_.scene_preset = impl_->attrString(scene.get(), "/scene", "preset");
    if (impl_->exists("/scene/resolved_toml"))
      static_.scene_resolved_toml = impl_->datasetString("/scene/resolved_toml");
  }

  {
    Handle g = impl_->openGroup("/geometry");
    auto a = [&](const char* n) { return impl_->attrDouble(g.get(), "/geometry", n); };
    RunGeometry& geo = static_.geometry;
    geo.workpiece_width_m = a("workpiece_width_m");
    geo.workpiece_height_m = a("workpiece_height_m");
    geo.thickness_m = a("thickness_m");
    geo.machined_surface_y_m = a("machined_surface_y_m");
    geo.depth_of_cut_m = a("depth_of_cut_m");
    geo.cut_length_m = a("cut_length_m");
    geo.disc_diameter_m = a("disc_diameter_m");
    geo.fibre_orientation_deg = a("fibre_orientation_deg");
    geo.rake_angle_deg = a("rake_angle_deg");
    geo.clearance_angle_deg = a("clearance_angle_deg");
    geo.edge_radius_m = a("edge_radius_m");
    geo.cutting_speed_m_per_s = a("cutting_speed_m_per_s");
    geo.time_step_s = a("time_step_s");
  }

  static_.radius_m = impl_->readArray<double>("/particles/radius_m", H5T_NATIVE_DOUBLE, 0);
  const std::size_t n = static_.radius_m.size();
  static_.kind = impl_->readArray<std::uint8_t>("/particles/kind", H5T_NATIVE_UINT8, 0, n);
  static_.clamped = impl_->readArray<std::uint8_t>("/particles/clamped", H5T_NATIVE_UINT8, 0, n);
  static_.initial_position_m = impl_->readVec2d("/particles/initial_position_m", n);
  static_.tool_outline_m = impl_->readVec2d("/tool/outline_m");
  if (static_.tool_outline_m.size() < 3)
    throw RunFileError(path, "/tool/outline_m", "outline needs at least 3 points");

  if (impl_->exists("/frames")) {
    Handle g = impl_->openGroup("/frames");
    int count = impl_->hasAttr(g.get(), "count")
                    ? static_cast<int>(impl_->attrInt(g.get(), "/frames", "count"))
                    : 0;
    // An interrupted run may have a count ahead of the groups written: keep what is there.
    int present = 0;
    while (present < count && impl_->exists(frameGroupName(present))) ++present;
    // Only the tail of a killed run may be missing: a gap, or any shortfall in a run that
    // was closed (it has /summary), is damage.
    if (present < count && (impl_->exists("/summary") || impl_->exists(frameGroupName(present + 1))))
      throw RunFileError(path, frameGroupName(present),
                         "missing (the file holds " + std::to_string(count) + " frames): the file is damaged");
    frame_count_ = present;
  }
}

RunReader::~RunReader() = default;

FrameState RunReader::readFrame(int k) const {
  SilenceHdf5Errors quiet;
  if (k < 0 || k >= frame_count_)
    throw RunFileError(path_, "/frames",
                       "frame " + std::to_string(k) + " out of range (file has " +
                           std::to_string(frame_count_) + " frames)");
  const std::string g = frameGroupName(k);
  Handle grp = impl_->openGroup(g);
  FrameState fs;
  fs.index = k;
  fs.time_s = impl_->attrDouble(grp.get(), g, "time_s");
  fs.step = impl_->attrInt(grp.get(), g, "step");
  fs.cut_length_m = impl_->attrDouble(grp.get(), g, "cut_length_m");
  fs.F_c_N_per_mm = impl_->attrDouble(grp.get(), g, "F_c_N_per_mm");
  fs.F_t_N_per_mm = impl_->attrDouble(grp.get(), g, "F_t_N_per_mm");
  auto tp = impl_->readAttrArray<double>(grp.get(), g, "tool_position_m", H5T_NATIVE_DOUBLE);
  if (tp.size() != 2) throw RunFileError(path_, g + "@tool_position_m", "expected 2 values");
  fs.tool_position_m = {tp[0], tp[1]};
  const std::size_t n = static_.particleCount();
  fs.position_m = impl_->readVec2d(g + "/position_m", n);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(fs.position_m[i][0]) || !std::isfinite(fs.position_m[i][1]))
      throw RunFileError(path_, g + "/position_m",
                         "disc " + std::to_string(i) + " of frame " + std::to_string(k) +
                             " has a non-finite position (NaN or infinity)");
  fs.rotation_rad = impl_->readArray<double>(g + "/rotation_rad", H5T_NATIVE_DOUBLE, 0, n);
  auto v = impl_->readArray<float>(g + "/velocity_m_per_s", H5T_NATIVE_FLOAT, 2, n);
  fs.velocity_m_per_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) fs.velocity_m_per_s[i] = {v[2 * i], v[2 * i + 1]};
  fs.damage = impl_->readArray<float>(g + "/damage", H5T_NATIVE_FLOAT, 0, n);
  fs.stress_MPa = impl_->readArray<float>(g + "/stress_MPa", H5T_NATIVE_FLOAT, 0, n);
  return fs;
}

ForceSeries RunReader::readForces() const {
  SilenceHdf5Errors quiet;
  ForceSeries s;
  if (!impl_->exists("/forces")) {
    // Every chipdem run writes it with /frames before its first step.
    if (impl_->exists("/frames")) throw RunFileError(path_, "/forces", "missing: the file is damaged");
    return s;
  }
  s.time_s = impl_->readArray<double>("/forces/time_s", H5T_NATIVE_DOUBLE, 0);
  const std::size_t t = s.time_s.size();
  s.cut_length_mm = impl_->readArray<double>("/forces/cut_length_mm", H5T_NATIVE_DOUBLE, 0, t);
  s.F_c_N_per_mm = impl_->readArray<double>("/forces/F_c_N_per_mm", H5T_NATIVE_DOUBLE, 0, t);
  s.F_t_N_per_mm = impl_->readArray<double>("/forces/F_t_N_per_mm", H5T_NATIVE_DOUBLE, 0, t);
  return s;
}

ToolPath RunReader::readToolPath() const {
  SilenceHdf5Errors quiet;
  ToolPath p;
  if (!impl_->exists("/tool/time_s")) return p;
  p.time_s = impl_->readArray<double>("/tool/time_s", H5T_NATIVE_DOUBLE, 0);
  const std::size_t t = p.time_s.size();
  const auto x = impl_->readArray<double>("/tool/position_x_m", H5T_NATIVE_DOUBLE, 0, t);
  const auto y = impl_->readArray<double>("/tool/position_y_m", H5T_NATIVE_DOUBLE, 0, t);
  p.position_m.reserve(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) p.position_m.push_back({x[k], y[k]});
  return p;
}

ToolContour RunReader::readToolContour() const {
  SilenceHdf5Errors quiet;
  ToolContour c;
  if (!impl_->exists("/tool/contour")) return c;
  const std::string g = "/tool/contour/";
  c.s_m = impl_->readArray<double>(g + "s_m", H5T_NATIVE_DOUBLE, 0);
  const std::size_t b = c.s_m.size();
  c.normal_pressure_MPa = impl_->readArray<double>(g + "normal_pressure_MPa", H5T_NATIVE_DOUBLE, 0, b);
  c.shear_stress_MPa = impl_->readArray<double>(g + "shear_stress_MPa", H5T_NATIVE_DOUBLE, 0, b);
  c.abrasion_index_J_per_m2 =
      impl_->readArray<double>(g + "abrasion_index_J_per_m2", H5T_NATIVE_DOUBLE, 0, b);
  return c;
}

std::optional<BondTable> RunReader::readBonds() const {
  SilenceHdf5Errors quiet;
  if (!impl_->exists("/bonds")) return std::nullopt;
  BondTable b;
  b.i = impl_->readArray<std::int32_t>("/bonds/i", H5T_NATIVE_INT32, 0);
  const std::size_t m = b.i.size();
  b.j = impl_->readArray<std::int32_t>("/bonds/j", H5T_NATIVE_INT32, 0, m);
  b.type = impl_->readArray<std::uint8_t>("/bonds/type", H5T_NATIVE_UINT8, 0, m);
  b.broken_time_s = impl_->readArray<double>("/bonds/broken_time_s", H5T_NATIVE_DOUBLE, 0, m);
  b.failure_mode = impl_->readArray<std::uint8_t>("/bonds/failure_mode", H5T_NATIVE_UINT8, 0, m);
  const auto n = static_cast<std::int64_t>(static_.particleCount());
  for (std::size_t k = 0; k < m; ++k)
    if (b.i[k] < 0 || b.i[k] >= n || b.j[k] < 0 || b.j[k] >= n)
      throw RunFileError(path_, "/bonds/i", "bond " + std::to_string(k) + " names a particle out of range");
  return b;
}

std::optional<FailureCensus> RunReader::readFailures() const {
  SilenceHdf5Errors quiet;
  if (!impl_->exists("/failures")) return std::nullopt;
  FailureCensus f;
  const std::string g = "/failures/";
  f.bond = impl_->readArray<std::int32_t>(g + "bond", H5T_NATIVE_INT32, 0);
  const std::size_t n = f.bond.size();
  auto doubles = [&](const char* name) { return impl_->readArray<double>(g + name, H5T_NATIVE_DOUBLE, 0, n); };
  f.time_s = doubles("time_s");
  f.bond_type = impl_->readArray<std::uint8_t>(g + "bond_type", H5T_NATIVE_UINT8, 0, n);
  f.mode = impl_->readArray<std::uint8_t>(g + "mode", H5T_NATIVE_UINT8, 0, n);
  f.axial_stress_MPa = doubles("axial_stress_MPa");
  f.bending_stress_MPa = doubles("bending_stress_MPa");
  f.damage = doubles("damage");
  f.tool_dx_um = doubles("tool_dx_um");
  f.tool_dy_um = doubles("tool_dy_um");
  f.tool_distance_um = doubles("tool_distance_um");
  return f;
}

std::optional<EnergySeries> RunReader::readEnergy() const {
  SilenceHdf5Errors quiet;
  if (!impl_->exists("/energy")) return std::nullopt;
  EnergySeries e;
  const std::string g = "/energy/";
  e.time_s = impl_->readArray<double>(g + "time_s", H5T_NATIVE_DOUBLE, 0);
  const std::size_t t = e.time_s.size();
  auto r = [&](const char* n) { return impl_->readArray<double>(g + n, H5T_NATIVE_DOUBLE, 0, t); };
  e.kinetic_J_per_mm = r("kinetic_J_per_mm");
  e.bond_J_per_mm = r("bond_J_per_mm");
  e.contact_J_per_mm = r("contact_J_per_mm");
  e.damping_dissipated_J_per_mm = r("damping_dissipated_J_per_mm");
  e.friction_dissipated_J_per_mm = r("friction_dissipated_J_per_mm");
  e.fracture_dissipated_J_per_mm = r("fracture_dissipated_J_per_mm");
  e.tool_work_J_per_mm = r("tool_work_J_per_mm");
  e.balance_error = r("balance_error");
  const auto optional = [&](const char* n) {
    return impl_->exists(g + n) ? r(n) : std::vector<double>(t, 0.0);
  };
  e.outflow_J_per_mm = optional("outflow_J_per_mm");
  e.boundary_spring_J_per_mm = optional("boundary_spring_J_per_mm");
  e.boundary_absorbed_J_per_mm = optional("boundary_absorbed_J_per_mm");
  return e;
}

std::optional<RunSummary> RunReader::readSummary() const {
  SilenceHdf5Errors quiet;
  if (!impl_->exists("/summary")) return std::nullopt;
  Handle g = impl_->openGroup("/summary");
  hid_t id = g.get();
  RunSummary s;
  // A summary written by a failing run may lack some statistics: read what is there.
  auto d = [&](const char* n, double& out) {
    if (impl_->hasAttr(id, n)) out = impl_->attrDouble(id, "/summary", n);
  };
  auto i = [&](const char* n, std::int64_t& out) {
    if (impl_->hasAttr(id, n)) out = impl_->attrInt(id, "/summary", n);
  };
  s.status = impl_->attrString(id, "/summary", "status");
  if (impl_->hasAttr(id, "message")) s.message = impl_->attrString(id, "/summary", "message");
  d("mean_F_c_N_per_mm", s.mean_F_c_N_per_mm);
  d("std_F_c_N_per_mm", s.std_F_c_N_per_mm);
  d("mean_F_t_N_per_mm", s.mean_F_t_N_per_mm);
  d("std_F_t_N_per_mm", s.std_F_t_N_per_mm);
  if (impl_->hasAttr(id, "steady_window_from_mm") && impl_->hasAttr(id, "steady_window_to_mm")) {
    s.steady_window_from_mm = impl_->attrDouble(id, "/summary", "steady_window_from_mm");
    s.steady_window_to_mm = impl_->attrDouble(id, "/summary", "steady_window_to_mm");
  }
  d("sem_F_c_N_per_mm", s.sem_F_c_N_per_mm);
  d("sem_F_t_N_per_mm", s.sem_F_t_N_per_mm);
  d("force_sem_share", s.force_sem_share);
  if (impl_->hasAttr(id, "stop_reason")) s.stop_reason = impl_->attrString(id, "/summary", "stop_reason");
  i("bonds_broken", s.bonds_broken);
  i("bonds_broken_fibre", s.bonds_broken_fibre);
  i("bonds_broken_matrix", s.bonds_broken_matrix);
  i("bonds_broken_interface", s.bonds_broken_interface);
  i("bonds_broken_tensile", s.bonds_broken_tensile);
  i("bonds_broken_shear", s.bonds_broken_shear);
  i("particles", s.particles);
  i("bonds", s.bonds);
  i("steps", s.steps);
  i("active_particle_steps", s.active_particle_steps);
  i("chip_particles", s.chip_particles);
  i("discs_outflow", s.discs_outflow);
  i("max_threads", s.max_threads);
  d("all_threads_step_share", s.all_threads_step_share);
  d("time_step_s", s.time_step_s);
  d("simulated_time_s", s.simulated_time_s);
  d("wall_time_s", s.wall_time_s);
  d("particle_steps_per_s", s.particle_steps_per_s);
  d("energy_balance_error", s.energy_balance_error);
  d("mass_scaling_factor", s.mass_scaling_factor);
  d("outflow_mass_kg_per_mm", s.outflow_mass_kg_per_mm);
  d("outflow_energy_J_per_mm", s.outflow_energy_J_per_mm);
  d("boundary_absorbed_J_per_mm", s.boundary_absorbed_J_per_mm);
  d("fastest_outflow_m_per_s", s.fastest_outflow_m_per_s);
  d("outflow_speed_bound_m_per_s", s.outflow_speed_bound_m_per_s);
  if (impl_->hasAttr(id, "outflow_momentum_N_s_per_mm")) {
    const auto m = impl_->readAttrArray<double>(id, "/summary", "outflow_momentum_N_s_per_mm", H5T_NATIVE_DOUBLE);
    if (m.size() != 2) throw RunFileError(path_, "/summary@outflow_momentum_N_s_per_mm", "expected 2 values");
    s.outflow_momentum_N_s_per_mm = {m[0], m[1]};
  }
  return s;
}

}  // namespace chipdem::io
