// libFuzzer target: the run.h5 reader (engine/io/run_reader) on damaged copies of a real run.h5.
// The seed file is named by CHIPDEM_FUZZ_RUN_FILE (run-fuzz.sh writes it with a tiny preview
// cut). Each input is a program of changes made to a copy of it through the HDF5 API
// (delete an object or an attribute, replace a dataset by one of another type, shape, size or
// with NaN, infinite or huge values, replace an attribute, change the frame count) or, when its
// first byte is odd, of bytes flipped inside the dataset chunks and object headers (checksummed
// in format_version 2). The copy is then read from memory (the reader's image constructor:
// no disk I/O per input) as `chipdem render` and `plot` read a file: every
// frame, the series, bonds, failures, energy and summary. The reader must succeed or throw
// RunFileError; anything else (a crash, another exception such as std::bad_alloc, a sanitizer
// report) is a bug.
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "engine/io/run_reader.h"

namespace {

struct Seed {
  std::vector<unsigned char> image;
  std::vector<std::string> objects;              // every group and dataset, "/" first
  std::vector<std::pair<haddr_t, hsize_t>> safe;  // chunks and object headers: where flips go
  std::string scratch;                           // the file the API changes are made in
};

herr_t visit(hid_t file, const char* name, const H5O_info_t* info, void* data) {
  auto& seed = *static_cast<Seed*>(data);
  const std::string path = std::string("/") + (std::strcmp(name, ".") == 0 ? "" : name);
  seed.objects.push_back(path);
  seed.safe.emplace_back(info->addr, 24);  // the header's start: its checksum covers it
  if (info->type == H5O_TYPE_DATASET) {
    const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    hsize_t chunks = 0;
    const hid_t space = H5Dget_space(d);
    if (H5Dget_num_chunks(d, space, &chunks) >= 0)
      for (hsize_t k = 0; k < chunks && k < 4; ++k) {
        haddr_t addr = HADDR_UNDEF;
        hsize_t size = 0;
        if (H5Dget_chunk_info(d, space, k, nullptr, nullptr, &addr, &size) >= 0 && size > 0)
          seed.safe.emplace_back(addr, size);
      }
    H5Sclose(space);
    H5Dclose(d);
  }
  return 0;
}

const Seed& seed() {
  static const Seed s = [] {
    Seed out;
    const char* path = std::getenv("CHIPDEM_FUZZ_RUN_FILE");
    if (!path) {
      std::fprintf(stderr, "fuzz_run_file: set CHIPDEM_FUZZ_RUN_FILE to a run.h5\n");
      std::abort();
    }
    std::ifstream in(path, std::ios::binary);
    out.image.assign(std::istreambuf_iterator<char>(in), {});
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0 || out.image.empty()) {
      std::fprintf(stderr, "fuzz_run_file: cannot read %s\n", path);
      std::abort();
    }
    H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC, visit, &out);
    H5Fclose(f);
    const char* dir = std::getenv("TMPDIR");
    out.scratch = std::string(dir ? dir : "/tmp") + "/fuzz_run_file." + std::to_string(::getpid()) + ".h5";
    return out;
  }();
  return s;
}

// Reads the input's bytes as small numbers.
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  unsigned u8() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  unsigned u16() { return u8() | (u8() << 8); }
  double value() {  // the values that break readers, and some ordinary ones
    switch (u8() % 10) {
      case 0: return std::nan("");
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return 1e300;
      case 4: return -1;
      case 5: return 0;
      case 6: return 2147483648.0;
      case 7: return -2147483649.0;
      case 8: return static_cast<double>(u16());
      default: return u16() * 1e-6;
    }
  }
};

hid_t fileType(unsigned which) {
  switch (which % 5) {
    case 0: return H5T_NATIVE_DOUBLE;
    case 1: return H5T_NATIVE_FLOAT;
    case 2: return H5T_NATIVE_INT32;
    case 3: return H5T_NATIVE_UINT8;
    default: return H5T_NATIVE_INT64;
  }
}

std::string parentOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Replaces dataset or attribute `name` of `loc` by one of a chosen type and shape.
void replaceDataset(hid_t file, const std::string& path, Bytes& in) {
  if (path == "/") return;
  H5Ldelete(file, path.c_str(), H5P_DEFAULT);
  const unsigned rank = 1 + in.u8() % 2;
  const unsigned kind = in.u8();
  hsize_t dims[2] = {0, 1 + in.u8() % 3u};
  switch (in.u8() % 6) {
    case 0: dims[0] = 0; break;
    case 1: dims[0] = 1; break;
    case 2: dims[0] = in.u16() % 4096; break;
    case 3: dims[0] = hsize_t(1) << (20 + in.u8() % 24); break;  // claims more than stored
    default: dims[0] = in.u8(); break;
  }
  const hsize_t maxdims[2] = {H5S_UNLIMITED, dims[1]};
  const hsize_t chunk[2] = {64, dims[1]};
  const hid_t space = H5Screate_simple(static_cast<int>(rank), dims, maxdims);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, static_cast<int>(rank), chunk);
  if (kind % 7 == 6) {  // a string where numbers belong
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    const hid_t d = H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dclose(d);
    H5Tclose(type);
  } else {
    const hid_t d = H5Dcreate2(file, path.c_str(), fileType(kind), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    const hsize_t values = dims[0] * (rank == 2 ? dims[1] : 1);
    if (d >= 0 && values > 0 && values <= 65536) {
      std::vector<double> v(values, in.value());
      for (unsigned k = 0, changes = in.u8() % 8; k < changes; ++k) v[in.u16() % values] = in.value();
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
    if (d >= 0) H5Dclose(d);
  }
  H5Pclose(dcpl);
  H5Sclose(space);
}

// Writes special values into a few elements of an existing dataset (same type and shape).
void poisonDataset(hid_t file, const std::string& path, Bytes& in) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return;
  const hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n > 0 && n <= 1 << 20) {
    std::vector<double> v(static_cast<std::size_t>(n));
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0) {
      for (unsigned k = 0, changes = 1 + in.u8() % 4; k < changes; ++k) v[in.u16() % v.size()] = in.value();
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
  }
  H5Sclose(space);
  H5Dclose(d);
}

// The name of attribute k of an object (empty when none).
std::string attributeName(hid_t obj, unsigned k) {
  H5O_info_t info;
  if (H5Oget_info(obj, &info) < 0 || info.num_attrs == 0) return "";
  char name[256] = {};
  if (H5Aget_name_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, k % info.num_attrs, name, sizeof name,
                         H5P_DEFAULT) < 0)
    return "";
  return name;
}

void replaceAttribute(hid_t obj, const std::string& name, Bytes& in) {
  if (name.empty()) return;
  H5Adelete(obj, name.c_str());
  const unsigned how = in.u8() % 5;
  if (how == 0) return;  // deleted
  if (how == 1) {        // a string
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 1 + in.u8() % 16);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char text[17] = "completedXXXXXXX";
    H5Awrite(a, type, text);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    return;
  }
  const hsize_t n = how == 2 ? 0 : how == 3 ? 1 : 1 + in.u8() % 4;
  const hid_t space = n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(obj, name.c_str(), fileType(in.u8()), space, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<double> v(n == 0 ? 1 : n);
  for (double& x : v) x = in.value();
  H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  H5Sclose(space);
}

// The damaged copy: changes through the HDF5 API, made in a scratch file (an image taken with
// H5Fget_file_image from a file open for writing lacks a valid superblock checksum, so the
// file is closed and read back).
std::vector<unsigned char> changed(const Seed& s, Bytes in) {
  {
    std::ofstream out(s.scratch, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(s.image.data()), static_cast<std::streamsize>(s.image.size()));
  }
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18);
  const hid_t f = H5Fopen(s.scratch.c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  std::vector<unsigned char> out;
  if (f < 0) return out;
  for (int op = 0; op < 8 && !in.empty(); ++op) {
    const std::string& path = s.objects[in.u16() % s.objects.size()];
    switch (in.u8() % 6) {
      case 0:
        if (path != "/") H5Ldelete(f, path.c_str(), H5P_DEFAULT);
        break;
      case 1: replaceDataset(f, path, in); break;
      case 2: poisonDataset(f, path, in); break;
      case 3:
      case 4: {
        const hid_t obj = H5Oopen(f, path.c_str(), H5P_DEFAULT);
        if (obj >= 0) {
          replaceAttribute(obj, attributeName(obj, in.u8()), in);
          H5Oclose(obj);
        }
        break;
      }
      default: {  // the frame count, with or without the groups it counts
        const hid_t g = H5Gopen2(f, "/frames", H5P_DEFAULT);
        if (g >= 0) {
          replaceAttribute(g, "count", in);
          H5Gclose(g);
        }
        break;
      }
    }
  }
  H5Fclose(f);
  std::ifstream back(s.scratch, std::ios::binary | std::ios::ate);
  out.resize(static_cast<std::size_t>(back.tellg()));
  back.seekg(0);
  back.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
  return out;
}

std::vector<unsigned char> flipped(const Seed& s, Bytes in) {
  std::vector<unsigned char> out = s.image;
  for (int k = 0; k < 16 && !in.empty(); ++k) {
    const auto& [addr, size] = s.safe[in.u16() % s.safe.size()];
    const std::size_t at = static_cast<std::size_t>(addr + in.u16() % size);
    const unsigned char mask = static_cast<unsigned char>(in.u8() | 1);
    if (at < out.size()) out[at] ^= mask;
  }
  return out;
}

void readAll(const std::vector<unsigned char>& image) {
  const chipdem::io::RunReader r("fuzz-run.h5", image);
  for (int k = 0; k < r.frameCount(); ++k) r.readFrame(k);
  r.readForces();
  r.readToolPath();
  r.readToolContour();
  r.readBonds();
  r.readFailures();
  r.readEnergy();
  r.readSummary();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Seed& s = seed();
  if (size == 0) return 0;
  Bytes in{data + 1, size - 1};
  const std::vector<unsigned char> image = (data[0] & 1) ? flipped(s, in) : changed(s, in);
  if (image.empty()) return 0;
  try {
    readAll(image);
  } catch (const chipdem::io::RunFileError&) {
  }
  return 0;
}
