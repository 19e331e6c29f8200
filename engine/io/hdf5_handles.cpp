#include "engine/io/hdf5_handles.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>

namespace chipdem::h5 {
namespace {

template <class T> hid_t nativeType();
template <> hid_t nativeType<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t nativeType<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t nativeType<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t nativeType<std::uint8_t>() { return H5T_NATIVE_UINT8; }

Handle scalarSpace() { return Handle(check(H5Screate(H5S_SCALAR), "create dataspace"), H5Sclose); }

Handle stringType(std::size_t length) {
  Handle t(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  H5Tset_size(t, length > 0 ? length : 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

}  // namespace

Handle fileAccess() {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "create file access properties"), H5Pclose);
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "select the file format", "1.8");
  return fapl;
}

Handle fileCreation() {
  Handle fcpl(check(H5Pcreate(H5P_FILE_CREATE), "create file creation properties"), H5Pclose);
  // Chunk index nodes for 2 x 4 chunks: most datasets have one chunk, and a node sized for the
  // default 64 would add 1.5 KB to each.
  check(H5Pset_istore_k(fcpl, 4), "set the chunk index size of", "the file");
  return fcpl;
}

Handle createGroup(hid_t parent, const std::string& name) {
  return Handle(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      "create group " + name),
                H5Gclose);
}

void writeAttribute(hid_t obj, const std::string& name, double value) {
  Handle space = scalarSpace();
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), "write attribute", name);
}

void writeAttribute(hid_t obj, const std::string& name, long value) {
  Handle space = scalarSpace();
  const std::int64_t v = value;
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a, H5T_NATIVE_INT64, &v), "write attribute", name);
}

void writeAttribute(hid_t obj, const std::string& name, const std::string& value) {
  Handle space = scalarSpace();
  Handle type = stringType(value.size() + 1);
  Handle a(check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a, type, value.c_str()), "write attribute", name);
}

void writeAttribute(hid_t obj, const std::string& name, const std::vector<double>& values) {
  const hsize_t dims[1] = {values.size()};
  Handle space(check(H5Screate_simple(1, dims, nullptr), "create dataspace"), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, values.data()), "write attribute", name);
}

void writeString(hid_t parent, const std::string& name, const std::string& value) {
  Handle space = scalarSpace();
  Handle type = stringType(value.size() + 1);
  Handle d(check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()), "write", name);
}

template <class T>
void writeDataset(hid_t parent, const std::string& name, const T* data, std::size_t size,
                  std::size_t columns) {
  const hsize_t dims[2] = {size / columns, columns};
  Handle space(check(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), "create dataspace"),
               H5Sclose);
  // Chunked with a Fletcher32 checksum per chunk, so that a damaged chunk fails its read
  // instead of reading as other numbers. Chunks of at most kChunkBytes; an empty dataset has
  // no chunk (HDF5 needs chunk dimensions >= 1 within the dataset's fixed size).
  Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "create properties"), H5Pclose);
  if (size != 0) {
    const std::size_t row_bytes = columns * sizeof(T);
    const hsize_t rows = dims[0];
    const hsize_t chunk_rows = std::max<hsize_t>(1, std::min<hsize_t>(rows, kChunkBytes / row_bytes));
    const hsize_t chunk[2] = {chunk_rows, columns};
    check(H5Pset_chunk(props, columns == 1 ? 1 : 2, chunk), "set the chunks of", name);
    check(H5Pset_fletcher32(props), "set the checksum of", name);
  }
  Handle d(check(H5Dcreate2(parent, name.c_str(), nativeType<T>(), space, H5P_DEFAULT,
                            props, H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  if (size != 0)
    check(H5Dwrite(d, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write", name);
}
template void writeDataset<double>(hid_t, const std::string&, const double*, std::size_t, std::size_t);
template void writeDataset<float>(hid_t, const std::string&, const float*, std::size_t, std::size_t);
template void writeDataset<std::int32_t>(hid_t, const std::string&, const std::int32_t*, std::size_t, std::size_t);
template void writeDataset<std::uint8_t>(hid_t, const std::string&, const std::uint8_t*, std::size_t, std::size_t);

void createExtendible(hid_t parent, const std::string& name) {
  const hsize_t dims[1] = {0}, max_dims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
  Handle space(check(H5Screate_simple(1, dims, max_dims), "create dataspace"), H5Sclose);
  Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "create properties"), H5Pclose);
  H5Pset_chunk(props, 1, chunk);
  check(H5Pset_fletcher32(props), "set the checksum of", name);
  Handle d(check(H5Dcreate2(parent, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, props,
                            H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
}

void appendDoubles(hid_t parent, const std::string& name, const std::vector<double>& values) {
  if (values.empty()) return;
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle old_space(check(H5Dget_space(d), "get dataspace of " + name), H5Sclose);
  hsize_t old_size[1];
  H5Sget_simple_extent_dims(old_space, old_size, nullptr);
  const hsize_t new_size[1] = {old_size[0] + values.size()};
  check(H5Dset_extent(d, new_size), "extend", name);
  Handle file_space(check(H5Dget_space(d), "get dataspace of " + name), H5Sclose);
  const hsize_t start[1] = {old_size[0]}, count[1] = {values.size()};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  Handle mem_space(check(H5Screate_simple(1, count, nullptr), "create dataspace"), H5Sclose);
  check(H5Dwrite(d, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, values.data()),
        "append to", name);
}

void setLength(hid_t parent, const std::string& name, std::size_t length) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  const hsize_t size[1] = {length};
  check(H5Dset_extent(d, size), "set the length of", name);
}

hsize_t datasetLength(hid_t parent, const std::string& name) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(check(H5Dget_space(d), "get dataspace of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw IoError("HDF5: cannot read the shape of " + name);
  if (rank == 0) return 1;
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  return n;
}

std::vector<std::string> linkNames(hid_t group) {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t at = 0;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &at, add, &names) < 0)
    throw IoError("HDF5: cannot list a group's members");
  return names;
}

void copyAttributes(hid_t src, hid_t dst, const std::vector<std::string>& except) {
  H5O_info_t info;
  if (H5Oget_info(src, &info) < 0) throw IoError("HDF5: cannot count attributes");
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    Handle a(check(H5Aopen_by_idx(src, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT),
                   "open attribute " + std::to_string(k)),
             H5Aclose);
    const ssize_t length = H5Aget_name(a, 0, nullptr);
    std::string name(length > 0 ? length : 0, '\0');
    H5Aget_name(a, name.size() + 1, name.data());
    bool skip = false;
    for (const std::string& e : except) skip = skip || e == name;
    if (skip) continue;
    Handle type(check(H5Aget_type(a), "read the type of attribute " + name), H5Tclose);
    Handle space(check(H5Aget_space(a), "read the shape of attribute " + name), H5Sclose);
    std::vector<unsigned char> bytes(H5Aget_storage_size(a));
    check(H5Aread(a, type, bytes.data()), "read attribute", name);
    Handle b(check(H5Acreate2(dst, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name),
             H5Aclose);
    check(H5Awrite(b, type, bytes.data()), "write attribute", name);
  }
}

void copyObject(hid_t src_loc, const std::string& name, hid_t dst_loc) {
  check(H5Ocopy(src_loc, name.c_str(), dst_loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT), "copy", name);
}

bool exists(hid_t loc, const std::string& name) {
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = name.find('/', pos);
    const std::string prefix = name.substr(0, next);
    if (!prefix.empty() && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

namespace {
Handle openAttribute(hid_t obj, const std::string& name) {
  return Handle(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
}
}  // namespace

double readDoubleAttribute(hid_t obj, const std::string& name) {
  Handle a = openAttribute(obj, name);
  double v = 0;
  check(H5Aread(a, H5T_NATIVE_DOUBLE, &v), "read attribute", name);
  return v;
}

long readLongAttribute(hid_t obj, const std::string& name) {
  Handle a = openAttribute(obj, name);
  std::int64_t v = 0;
  check(H5Aread(a, H5T_NATIVE_INT64, &v), "read attribute", name);
  return static_cast<long>(v);
}

std::vector<double> readDoubleArrayAttribute(hid_t obj, const std::string& name) {
  Handle a = openAttribute(obj, name);
  Handle space(check(H5Aget_space(a), "get dataspace of " + name), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) throw IoError("HDF5: cannot read the size of attribute " + name);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) check(H5Aread(a, H5T_NATIVE_DOUBLE, v.data()), "read attribute", name);
  return v;
}

namespace {
std::string readFixedString(hid_t type_id, const std::string& name,
                            const std::function<herr_t(hid_t, void*)>& read) {
  if (H5Tget_class(type_id) != H5T_STRING || H5Tis_variable_str(type_id) > 0)
    throw IoError("HDF5: " + name + " is not a fixed-length string");
  const std::size_t size = H5Tget_size(type_id);
  if (size == 0) throw IoError("HDF5: " + name + " has no size");
  std::string buffer(size, '\0');
  Handle mem(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  H5Tset_size(mem, size);
  H5Tset_strpad(mem, H5T_STR_NULLTERM);
  H5Tset_cset(mem, H5Tget_cset(type_id));
  check(read(mem, buffer.data()), "read", name);
  buffer.resize(std::strlen(buffer.c_str()));
  return buffer;
}
}  // namespace

std::string readStringAttribute(hid_t obj, const std::string& name) {
  Handle a = openAttribute(obj, name);
  Handle space(check(H5Aget_space(a), "get dataspace of " + name), H5Sclose);
  // One string: HDF5 reads every element into the buffer, which holds one.
  if (H5Sget_simple_extent_npoints(space) != 1) throw IoError("HDF5: " + name + " is not a single string");
  Handle t(check(H5Aget_type(a), "get the type of " + name), H5Tclose);
  return readFixedString(t, name, [&](hid_t mem, void* buf) { return H5Aread(a, mem, buf); });
}

std::string readString(hid_t parent, const std::string& name) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(check(H5Dget_space(d), "get dataspace of " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space) != 1) throw IoError("HDF5: " + name + " is not a single string");
  Handle t(check(H5Dget_type(d), "get the type of " + name), H5Tclose);
  return readFixedString(t, name, [&](hid_t mem, void* buf) {
    return H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  });
}

template <class T>
std::vector<T> readDataset(hid_t parent, const std::string& name) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(check(H5Dget_space(d), "get dataspace of " + name), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) throw IoError("HDF5: cannot read the size of " + name);
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0)
    check(H5Dread(d, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read", name);
  return v;
}
template std::vector<double> readDataset<double>(hid_t, const std::string&);
template std::vector<float> readDataset<float>(hid_t, const std::string&);
template std::vector<std::int32_t> readDataset<std::int32_t>(hid_t, const std::string&);
template std::vector<std::uint8_t> readDataset<std::uint8_t>(hid_t, const std::string&);

}  // namespace chipdem::h5
