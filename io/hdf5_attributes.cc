// The root attributes of an HDF5 hit file (io/hdf5_common.h): every value is read exactly,
// or refused with its name. Before, integers were read through `long long`, and HDF5's
// conversion saturates: run = 2^64 − 1 (uint64) came back as 2^63 − 1.
#include <cstring>
#include <vector>

#include "io/hdf5_common.h"
#include "io/input_error.h"

namespace sdhcal::hdf5 {
namespace {

struct Collector {
  RootAttributes* out = nullptr;
  std::string bad_name, reason;  // the attribute that stopped the iteration, and why
};

// A string attribute's bytes. Fixed-length strings are cut at their padding; a NUL byte
// before the end of the value is refused (no format can carry it).
bool ReadString(hid_t attr, hid_t type, std::string* value, std::string* reason) {
  if (H5Tis_variable_str(type) > 0) {
    char* s = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(attr, mem.get(), &s) < 0) {
      *reason = "cannot read the string";
      return false;
    }
    if (s) {
      *value = s;
      H5free_memory(s);
    }
    return true;
  }
  const size_t size = H5Tget_size(type);
  // A fixed string holds its terminator, if any: one byte more than the longest value.
  if (size > kMaxMetadataValueBytes + 1) {
    *reason = "string of " + std::to_string(size) + " bytes, more than " +
              std::to_string(kMaxMetadataValueBytes);
    return false;
  }
  std::vector<char> buf(size + 1, '\0');
  if (H5Aread(attr, type, buf.data()) < 0) {
    *reason = "cannot read the string";
    return false;
  }
  size_t end = std::strlen(buf.data());
  for (size_t n = end; n < size; ++n) {
    if (buf[n] != '\0') {
      *reason = "string contains a NUL byte";
      return false;
    }
  }
  if (H5Tget_strpad(type) == H5T_STR_SPACEPAD) {
    while (end > 0 && buf[end - 1] == ' ') --end;
  }
  value->assign(buf.data(), end);
  return true;
}

// Integers and floats as exact decimal text; a type wider than 64 bits is refused rather
// than rounded. Returns false with *reason, or true (*skip for types without metadata).
bool ReadValue(hid_t attr, std::string* value, bool* skip, std::string* reason) {
  Handle type(H5Aget_type(attr), H5Tclose);
  // Each value below is read into room for one element: an array attribute would overflow it.
  Handle space(H5Aget_space(attr), H5Sclose);
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (points != 1) {
    *reason = "has " + std::to_string(points) + " values, expected one";
    return false;
  }
  const H5T_class_t cls = H5Tget_class(type.get());
  const size_t size = H5Tget_size(type.get());
  if (cls == H5T_STRING) return ReadString(attr, type.get(), value, reason);
  if ((cls == H5T_INTEGER || cls == H5T_FLOAT) && size > 8) {
    *reason = "a " + std::to_string(8 * size) + "-bit number, wider than 64 bits";
    return false;
  }
  herr_t status = 0;
  if (cls == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_NONE) {
    unsigned long long v = 0;
    status = H5Aread(attr, H5T_NATIVE_ULLONG, &v);
    *value = std::to_string(v);
  } else if (cls == H5T_INTEGER) {
    long long v = 0;
    status = H5Aread(attr, H5T_NATIVE_LLONG, &v);
    *value = std::to_string(v);
  } else if (cls == H5T_FLOAT) {
    double v = 0;
    status = H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
    *value = FormatDouble(v);
  } else {
    *skip = true;  // compound, enum, … attributes carry no run metadata
    return true;
  }
  if (status < 0) *reason = "cannot read the value";
  return status >= 0;
}

// H5Aiterate2 callback. No exception may cross HDF5's C frames: a problem stops the
// iteration (return 1) and is reported after it.
herr_t Collect(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto* c = static_cast<Collector*>(data);
  Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  std::string value;
  bool skip = false;
  if (!attr.ok()) {
    c->reason = "cannot open";
  } else if (ReadValue(attr.get(), &value, &skip, &c->reason) && !skip) {
    const std::string key = name;
    if (key == "format") {
      c->out->format = value;
    } else if (key == "version") {
      c->out->version = value;
    } else {
      c->reason = c->out->metadata.AddFromFile(key, value);
    }
  }
  if (c->reason.empty()) return 0;
  c->bad_name = name;
  return 1;
}

}  // namespace

RootAttributes ReadRootAttributes(hid_t file, const std::string& path) {
  RootAttributes out;
  Collector c;
  c.out = &out;
  hsize_t idx = 0;
  if (H5Aiterate2(file, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, Collect, &c) < 0) {
    // Creation order not tracked (a file of another tool): name order.
    out = RootAttributes();
    c = Collector{&out, "", ""};
    idx = 0;
    if (H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, &idx, Collect, &c) < 0) {
      throw InputError(path + ": cannot read the root attributes");
    }
  }
  if (!c.reason.empty()) {
    throw InputError::At(path, "attribute /" + Printable(c.bad_name), c.reason);
  }
  return out;
}

}  // namespace sdhcal::hdf5
