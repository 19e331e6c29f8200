#pragma once
// RAII ownership of HDF5 identifiers and small helpers shared by the writer.
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace chipdem::h5 {

class IoError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { reset(); id_ = o.id_; closer_ = o.closer_; o.id_ = -1; }
    return *this;
  }
  ~Handle() { reset(); }
  void reset() { if (id_ >= 0 && closer_) closer_(id_); id_ = -1; }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

inline hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw IoError("HDF5: cannot " + what);
  return id;
}
inline void check(herr_t status, const char* what, const std::string& name) {
  if (status < 0) throw IoError(std::string("HDF5: cannot ") + what + " " + name);
}

// File access properties for the files chipdem writes: HDF5's 1.8 object format, whose
// metadata (object headers, link and attribute indices) carry checksums, so that damaged
// metadata fails to read instead of reading as "missing".
Handle fileAccess();
// File creation properties to go with it (a small chunk index: most datasets have one chunk).
Handle fileCreation();
// Largest chunk of a dataset written by writeDataset (each chunk carries its Fletcher32 checksum).
inline constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

Handle createGroup(hid_t parent, const std::string& name);
void writeAttribute(hid_t obj, const std::string& name, double value);
void writeAttribute(hid_t obj, const std::string& name, long value);
void writeAttribute(hid_t obj, const std::string& name, const std::string& value);
void writeAttribute(hid_t obj, const std::string& name, const std::vector<double>& values);
void writeString(hid_t parent, const std::string& name, const std::string& value);
// Chunked (at most kChunkBytes a chunk) with a Fletcher32 checksum per chunk; an empty one is
// contiguous.
template <class T>
void writeDataset(hid_t parent, const std::string& name, const T* data, std::size_t size,
                  std::size_t columns = 1);
template <class T, class Allocator>
void writeDataset(hid_t parent, const std::string& name, const std::vector<T, Allocator>& data,
                  std::size_t columns = 1) {
  writeDataset(parent, name, data.data(), data.size(), columns);
}
// 1-D extendible f64 dataset, chunked, with Fletcher32 checksums; appendDoubles grows it.
void createExtendible(hid_t parent, const std::string& name);
void appendDoubles(hid_t parent, const std::string& name, const std::vector<double>& values);
// Sets the length of a 1-D extendible dataset (shrinks it on resume).
void setLength(hid_t parent, const std::string& name, std::size_t length);
hsize_t datasetLength(hid_t parent, const std::string& name);

// Copying between files (resume): the names of a group's links, in name order; every attribute
// of src onto dst but those named in `except` (fixed-size types, as this writer writes them);
// an object with everything below it.
std::vector<std::string> linkNames(hid_t group);
void copyAttributes(hid_t src, hid_t dst, const std::vector<std::string>& except = {});
void copyObject(hid_t src_loc, const std::string& name, hid_t dst_loc);

// Reading (throw IoError naming the object).
bool exists(hid_t loc, const std::string& name);
double readDoubleAttribute(hid_t obj, const std::string& name);
long readLongAttribute(hid_t obj, const std::string& name);
std::string readStringAttribute(hid_t obj, const std::string& name);
std::vector<double> readDoubleArrayAttribute(hid_t obj, const std::string& name);
std::string readString(hid_t parent, const std::string& name);
template <class T>
std::vector<T> readDataset(hid_t parent, const std::string& name);

}  // namespace chipdem::h5
