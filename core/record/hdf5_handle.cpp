#include "record/hdf5_handle.hpp"

#include <fstream>
#include <optional>

#include "record/global_heap_check.hpp"

namespace flotsam::record::h5 {

namespace {

Handle scalar_space() {
  return check(H5Screate(H5S_SCALAR), H5Sclose, "cannot make a dataspace");
}

// Create (or replace) attribute `name` of `type` and `space` on obj
Handle attr_create(hid_t obj, const std::string& name, hid_t type, hid_t space) {
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "cannot replace attribute " + name);
  return check(H5Acreate2(obj, name.c_str(), type, space, kDefault, kDefault), H5Aclose,
               "cannot create attribute " + name);
}

Handle attr_open(hid_t obj, const std::string& name) {
  QuietErrors quiet;
  return check(H5Aopen(obj, name.c_str(), kDefault), H5Aclose, "missing attribute '" + name + "'");
}

void require_number_type(hid_t type, const std::string& name) {
  const H5T_class_t c = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if ((c != H5T_INTEGER && c != H5T_FLOAT) || size == 0 || size > 8)
    throw RecordError(name + " does not hold numbers (its type is " +
                      (c == H5T_INTEGER || c == H5T_FLOAT ? "a number of " + std::to_string(size) + " bytes"
                                                          : std::string("not a number")) +
                      ")");
}

}  // namespace

void require_number_dataset(hid_t dataset, const std::string& name) {
  const Handle type = check(H5Dget_type(dataset), H5Tclose, "cannot read the type of " + name);
  require_number_type(type.get(), name);
}

void require_number_attribute(hid_t attribute, const std::string& name) {
  const Handle type = check(H5Aget_type(attribute), H5Tclose, "cannot read the type of attribute " + name);
  require_number_type(type.get(), "attribute '" + name + "'");
}

void write_attr(hid_t obj, const std::string& name, std::string_view value) {
  const Handle type = vlen_string_type();
  const Handle space = scalar_space();
  const Handle a = attr_create(obj, name, type.get(), space.get());
  const std::string s(value);
  const char* p = s.c_str();
  check(H5Awrite(a.get(), type.get(), &p), "cannot write attribute " + name);
}

void write_attr(hid_t obj, const std::string& name, double value) {
  const Handle space = scalar_space();
  const Handle a = attr_create(obj, name, H5T_NATIVE_DOUBLE, space.get());
  check(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value), "cannot write attribute " + name);
}

void write_attr(hid_t obj, const std::string& name, long long value) {
  const Handle space = scalar_space();
  const Handle a = attr_create(obj, name, H5T_NATIVE_LLONG, space.get());
  check(H5Awrite(a.get(), H5T_NATIVE_LLONG, &value), "cannot write attribute " + name);
}

void write_attr(hid_t obj, const std::string& name, const std::vector<double>& values) {
  const hsize_t n = values.size();
  const Handle space = check(H5Screate_simple(1, &n, nullptr), H5Sclose, "cannot make a dataspace");
  const Handle a = attr_create(obj, name, H5T_NATIVE_DOUBLE, space.get());
  check(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, values.data()), "cannot write attribute " + name);
}

bool has_attr(hid_t obj, const std::string& name) {
  QuietErrors quiet;
  return H5Aexists(obj, name.c_str()) > 0;
}

std::string read_attr_string(hid_t obj, const std::string& name) {
  const Handle a = attr_open(obj, name);
  const Handle ftype = check(H5Aget_type(a.get()), H5Tclose, "cannot read attribute " + name);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw RecordError("attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(ftype.get()) > 0) {
    const Handle type = vlen_string_type();
    char* p = nullptr;
    check(H5Aread(a.get(), type.get(), &p), "cannot read attribute " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype.get());
  if (size > kMaxFixedString)
    throw RecordError("attribute '" + name + "' is a string of " + std::to_string(size) + " bytes (at most " +
                      std::to_string(kMaxFixedString) + " expected)");
  std::string s(size, '\0');
  check(H5Aread(a.get(), ftype.get(), s.data()), "cannot read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

double read_attr_double(hid_t obj, const std::string& name) {
  const Handle a = attr_open(obj, name);
  require_number_attribute(a.get(), name);
  double v = 0.0;
  check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v), "cannot read attribute " + name);
  return v;
}

long long read_attr_int(hid_t obj, const std::string& name) {
  const Handle a = attr_open(obj, name);
  require_number_attribute(a.get(), name);
  long long v = 0;
  check(H5Aread(a.get(), H5T_NATIVE_LLONG, &v), "cannot read attribute " + name);
  return v;
}

std::vector<double> read_attr_doubles(hid_t obj, const std::string& name) {
  const Handle a = attr_open(obj, name);
  require_number_attribute(a.get(), name);
  const Handle space = check(H5Aget_space(a.get()), H5Sclose, "cannot read attribute " + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw RecordError("cannot read attribute " + name);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()), "cannot read attribute " + name);
  return v;
}

void write_string_dataset(hid_t parent, const std::string& name, std::string_view text) {
  const Handle type = vlen_string_type();
  const Handle space = scalar_space();
  const Handle d = check(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), kDefault,
                                    kDefault, kDefault),
                         H5Dclose, "cannot create dataset " + name);
  const std::string s(text);
  const char* p = s.c_str();
  check(H5Dwrite(d.get(), type.get(), kDefault, kDefault, kDefault, &p),
        "cannot write dataset " + name);
}

std::string read_string_dataset(hid_t parent, const std::string& name) {
  const Handle d = dataset_open(parent, name);
  const Handle ftype = check(H5Dget_type(d.get()), H5Tclose, "cannot read dataset " + name);
  if (H5Tget_class(ftype.get()) != H5T_STRING || H5Tis_variable_str(ftype.get()) <= 0)
    throw RecordError("dataset '" + name + "' is not a variable-length string");
  // One string: a damaged dataspace of many would have HDF5 convert (and
  // allocate for) all of them into room for one pointer (fuzz finding:
  // 2^29 + 1 strings, a 4 GB allocation).
  const Handle space = check(H5Dget_space(d.get()), H5Sclose, "cannot read dataset " + name);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count != 1) {
    throw RecordError("dataset '" + name + "' holds " + std::to_string(count) + " strings, not one (damaged file)");
  }
  // The string's length as stored (HDF5's variable-length descriptor in the
  // raw data: a 4-byte little-endian length, then the global heap id): HDF5
  // allocates that much before it reads the heap, so a damaged length larger
  // than the file is refused first (fuzz finding: a 4 GB allocation).
  const haddr_t offset = H5Dget_offset(d.get());
  if (offset != HADDR_UNDEF) {
    const ssize_t name_size = H5Fget_name(d.get(), nullptr, 0);
    std::string file(name_size > 0 ? static_cast<std::size_t>(name_size) : 0, '\0');
    if (name_size > 0) H5Fget_name(d.get(), file.data(), file.size() + 1);
    std::ifstream in(file, std::ios::binary);
    unsigned char b[4] = {0, 0, 0, 0};
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(reinterpret_cast<char*>(b), 4);
    in.seekg(0, std::ios::end);
    const auto file_size = static_cast<unsigned long long>(in.tellg());
    const unsigned long long length = b[0] | b[1] << 8 | b[2] << 16 | static_cast<unsigned long long>(b[3]) << 24;
    if (in && length > file_size) {
      throw RecordError("dataset '" + name + "' claims a string of " + std::to_string(length) +
                        " bytes in a file of " + std::to_string(file_size) + " (damaged file)");
    }
    // The heap id after the length must name an object of its collection:
    // HDF5 reads past its object table otherwise (fuzz finding, session 7).
    if (in) {
      if (const std::optional<std::string> bad = bad_global_heap_id(file, offset))
        throw RecordError("dataset '" + name + "': " + *bad + " (damaged file)");
    }
  }
  const Handle type = vlen_string_type();
  char* p = nullptr;
  check(H5Dread(d.get(), type.get(), kDefault, kDefault, kDefault, &p),
        "cannot read dataset " + name);
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

void write_prefix(hid_t parent, const std::string& name, hid_t type, const void* data, hsize_t count) {
  if (count == 0) return;
  const Handle d = dataset_open(parent, name);
  const Handle file_space = check(H5Dget_space(d.get()), H5Sclose, "cannot select in " + name);
  const hsize_t start = 0;
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
        "cannot select in " + name);
  const Handle mem = check(H5Screate_simple(1, &count, nullptr), H5Sclose, "cannot make a dataspace");
  check(H5Dwrite(d.get(), type, mem.get(), file_space.get(), kDefault, data), "cannot write " + name);
}

void read_prefix(hid_t parent, const std::string& name, hid_t type, void* data, hsize_t count) {
  if (count == 0) return;
  const Handle d = dataset_open(parent, name);
  require_number_dataset(d.get(), name);
  const std::vector<hsize_t> dims = extent(d.get());
  if (dims.size() != 1 || dims[0] < count) throw RecordError(name + " is shorter than expected (damaged file)");
  const Handle file_space = check(H5Dget_space(d.get()), H5Sclose, "cannot select in " + name);
  const hsize_t start = 0;
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
        "cannot select in " + name);
  const Handle mem = check(H5Screate_simple(1, &count, nullptr), H5Sclose, "cannot make a dataspace");
  check(H5Dread(d.get(), type, mem.get(), file_space.get(), kDefault, data),
        "cannot read " + name + " (damaged file)");
}

std::vector<hsize_t> extent(hid_t dataset) {
  const Handle space = check(H5Dget_space(dataset), H5Sclose, "cannot read a dataset's extent");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw RecordError("cannot read a dataset's extent");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

}  // namespace flotsam::record::h5
