#include "tests/fuzz/structured_hdf5.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace eglider::fuzz {
namespace {

// Departures are rarer than the expected value: a byte picks one of kChoices outcomes, and only
// the first few are departures, so that a random byte seldom breaks an object and most inputs
// reach deep into the loader (with 16 outcomes, 9 in 10 inputs were refused at the first few
// objects).
constexpr unsigned kChoices = 64;
constexpr hsize_t kMaxOtherExtent = 7;  // other shapes stay small: thousands of execs/s
constexpr hsize_t kHugeExtent = hsize_t{1} << 28;

hid_t string_type(bool variable, std::size_t fixed_size) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, variable ? H5T_VARIABLE : std::max<std::size_t>(fixed_size, 1));
  return type;
}

hid_t compound_type() {
  struct Pair {
    double value;
    int code;
  };
  const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(Pair));
  H5Tinsert(type, "value", HOFFSET(Pair, value), H5T_NATIVE_DOUBLE);
  H5Tinsert(type, "code", HOFFSET(Pair, code), H5T_NATIVE_INT);
  return type;
}

}  // namespace

StructuredFile::StructuredFile(const std::uint8_t* data, std::size_t size,
                               std::vector<std::string> names)
    : bytes_(data, size), names_(std::move(names)) {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(access, 64 * 1024, 0);
  // Old or new object header formats: both are what real writers produce.
  if (pick(2) == 1)
    H5Pset_libver_bounds(access, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  file_ = H5Fcreate("structured.h5", H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
}

StructuredFile::~StructuredFile() {
  for (hid_t id : open_)
    H5Oclose(id);
  if (file_ >= 0)
    H5Fclose(file_);
}

hid_t StructuredFile::keep(hid_t id) {
  if (id >= 0)
    open_.push_back(id);
  return id;
}

double StructuredFile::number(double expected) {
  switch (pick(kChoices)) {
    case 1:
      return std::numeric_limits<double>::quiet_NaN();
    case 2:
      return std::numeric_limits<double>::infinity();
    case 3:
      return -std::numeric_limits<double>::infinity();
    case 4:
      return 0.0;
    case 5:
      return -expected;
    case 6:
      return std::numeric_limits<double>::max();
    case 7:
      return -std::numeric_limits<double>::max();
    case 8:
      return std::numeric_limits<double>::denorm_min();
    case 9:
      return 9007199254740993.0;  // 2^53 + 1, rounds to 2^53
    case 10:
      return std::nextafter(expected, std::numeric_limits<double>::infinity());
    case 11:
      return expected * 1e6;
    case 12:
      return bytes_.ConsumeFloatingPoint<double>();
    case 13:
      return expected + bytes_.ConsumeIntegralInRange<int>(-3, 3);
    default:
      return expected;
  }
}

const std::string& StructuredFile::name(const std::string& expected) {
  if (pick(kChoices) != 1 || names_.empty())
    return expected;
  return names_[bytes_.ConsumeIntegralInRange<std::size_t>(0, names_.size() - 1)];
}

std::string StructuredFile::text(const std::string& expected) {
  switch (pick(kChoices)) {
    case 1:
      return "";
    case 2:
      return name(expected) == expected ? names_.front() : name(expected);
    case 3:
      return bytes_.ConsumeRandomLengthString(64);
    case 4:
      return expected + bytes_.ConsumeRandomLengthString(8);
    case 5:
      return std::string(4096 + bytes_.ConsumeIntegralInRange<int>(0, 70000), 'x');
    case 6:
      return expected.empty() ? expected : expected.substr(0, expected.size() - 1);
    default:
      return expected;
  }
}

void StructuredFile::write_attribute(hid_t object, const std::string& name, hid_t type, hid_t space,
                                     const void* data) {
  const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attribute >= 0) {
    if (data != nullptr)
      H5Awrite(attribute, type, data);
    H5Aclose(attribute);
  }
}

std::vector<hsize_t> StructuredFile::other_dims() {
  std::vector<hsize_t> dims(pick(5));
  for (hsize_t& d : dims)
    d = pick(8) == 7 ? kHugeExtent : bytes_.ConsumeIntegralInRange<hsize_t>(0, kMaxOtherExtent);
  return dims;
}

// An attribute of any type and shape the bytes choose: what a confused writer might leave.
void StructuredFile::any_attribute(hid_t object, const std::string& name) {
  std::vector<hsize_t> dims(pick(3));
  hsize_t count = 1;
  for (hsize_t& d : dims) {
    d = bytes_.ConsumeIntegralInRange<hsize_t>(0, 4);
    count *= d;
  }
  hid_t space;
  switch (pick(3)) {
    case 1:
      space = H5Screate(H5S_NULL);
      count = 0;
      break;
    default:
      space = dims.empty() ? H5Screate(H5S_SCALAR)
                           : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  }
  std::vector<double> numbers(count);
  for (double& x : numbers)
    x = number(1.0);
  switch (pick(8)) {
    case 0:
      write_attribute(object, name, H5T_NATIVE_DOUBLE, space, numbers.data());
      break;
    case 1:
      write_attribute(object, name, H5T_NATIVE_FLOAT, space, nullptr);
      break;
    case 2: {
      std::vector<long long> integers(count, bytes_.ConsumeIntegral<long long>());
      write_attribute(object, name, H5T_NATIVE_LLONG, space, integers.data());
      break;
    }
    case 3: {
      std::vector<unsigned> integers(count, bytes_.ConsumeIntegral<unsigned>());
      write_attribute(object, name, H5T_NATIVE_UINT, space, integers.data());
      break;
    }
    case 4: {
      const hid_t type = string_type(true, 0);
      std::vector<std::string> texts(count);
      std::vector<const char*> pointers(count);
      for (hsize_t i = 0; i < count; ++i) {
        texts[i] = text(name);
        pointers[i] = texts[i].c_str();
      }
      write_attribute(object, name, type, space, pointers.data());
      H5Tclose(type);
      break;
    }
    case 5: {
      const std::size_t size = bytes_.ConsumeIntegralInRange<std::size_t>(1, 16);
      const hid_t type = string_type(false, size);
      std::string packed = bytes_.ConsumeBytesAsString(size * count);
      packed.resize(size * count, '\0');
      write_attribute(object, name, type, space, packed.data());
      H5Tclose(type);
      break;
    }
    case 6: {
      const hid_t type = compound_type();
      write_attribute(object, name, type, space, nullptr);
      H5Tclose(type);
      break;
    }
    default:
      write_attribute(object, name, H5T_STD_I8BE, space, nullptr);
  }
  H5Sclose(space);
}

void StructuredFile::string_attribute(hid_t object, const std::string& attribute,
                                      const std::string& expected) {
  switch (pick(kChoices)) {
    case 1:
      return;  // missing
    case 2:
      any_attribute(object, name(attribute));
      return;
    case 3:
      strings_attribute(object, attribute, {expected, text(expected)});
      return;
    default:
      break;
  }
  const std::string value = text(expected);
  const bool variable = pick(2) == 1;
  const hid_t type = string_type(variable, value.size() + (pick(2) == 1 ? 0 : 1));
  if (pick(4) == 1)
    H5Tset_cset(type, H5T_CSET_UTF8);
  if (pick(16) == 1)
    H5Tset_strpad(type, H5T_STR_SPACEPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const char* pointer = value.c_str();
  std::string padded = value;
  padded.resize(std::max<std::size_t>(H5Tget_size(type), 1), '\0');
  write_attribute(object, name(attribute), type, space,
                  variable ? static_cast<const void*>(&pointer) : padded.data());
  H5Sclose(space);
  H5Tclose(type);
}

void StructuredFile::strings_attribute(hid_t object, const std::string& attribute,
                                       const std::vector<std::string>& expected) {
  switch (pick(kChoices)) {
    case 1:
      return;
    case 2:
      any_attribute(object, name(attribute));
      return;
    case 3:
      string_attribute(object, attribute, expected.empty() ? "" : expected.front());
      return;
    default:
      break;
  }
  std::vector<std::string> values = expected;
  if (pick(16) == 1)
    values.resize(pick(5));
  for (std::string& v : values)
    v = text(v);
  const hsize_t count = values.size();
  const hid_t space = H5Screate_simple(1, &count, nullptr);
  if (pick(2) == 1) {
    const hid_t type = string_type(true, 0);
    std::vector<const char*> pointers;
    for (const std::string& v : values)
      pointers.push_back(v.c_str());
    write_attribute(object, name(attribute), type, space, pointers.data());
    H5Tclose(type);
  } else {
    std::size_t size = 1;
    for (const std::string& v : values)
      size = std::max(size, v.size() + 1);
    const hid_t type = string_type(false, size);
    std::string packed(size * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
      std::memcpy(&packed[i * size], values[i].data(), values[i].size());
    write_attribute(object, name(attribute), type, space, packed.data());
    H5Tclose(type);
  }
  H5Sclose(space);
}

void StructuredFile::number_attribute(hid_t object, const std::string& attribute, double expected) {
  switch (pick(kChoices)) {
    case 1:
      return;
    case 2:
      any_attribute(object, name(attribute));
      return;
    case 3:
      string_attribute(object, attribute, "1");
      return;
    case 4:
      numbers_attribute(object, attribute, {expected, expected});
      return;
    default:
      break;
  }
  numbers_attribute(object, attribute, {expected});
}

void StructuredFile::numbers_attribute(hid_t object, const std::string& attribute,
                                       const std::vector<double>& expected) {
  switch (pick(kChoices)) {
    case 1:
      return;
    case 2:
      any_attribute(object, name(attribute));
      return;
    default:
      break;
  }
  std::vector<double> values = expected;
  if (pick(kChoices) == 1)
    values.resize(pick(9), 0.0);
  for (double& v : values)
    v = number(v);
  const hsize_t count = values.size();
  // One value is often stored as a scalar (h5py, openPMD-api do).
  const hid_t space =
      count == 1 && pick(4) != 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr);
  const hid_t stored = pick(kChoices);
  hid_t type = H5T_IEEE_F64LE;
  if (stored == 1)
    type = H5T_IEEE_F32BE;
  else if (stored == 2)
    type = H5T_STD_I64LE;
  else if (stored == 3)
    type = H5T_STD_U8LE;
  const hid_t a =
      H5Acreate2(object, name(attribute).c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    H5Awrite(a, H5T_NATIVE_DOUBLE, values.data());
    H5Aclose(a);
  }
  H5Sclose(space);
}

hid_t StructuredFile::group(hid_t location, const std::string& group_name) {
  return keep(
      H5Gcreate2(location, name(group_name).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
}

hid_t StructuredFile::dataset(hid_t location, const std::string& dataset_name,
                              const std::vector<hsize_t>& expected_dims,
                              std::vector<double> values) {
  const std::string& link = name(dataset_name);
  switch (pick(kChoices)) {
    case 1:
      return -1;  // missing
    case 2:
      return group(location, link);
    case 3:
      H5Lcreate_soft(("/" + names_.front() + "_dangling").c_str(), location, link.c_str(),
                     H5P_DEFAULT, H5P_DEFAULT);
      return -1;
    default:
      break;
  }
  std::vector<hsize_t> dims = expected_dims;
  if (pick(kChoices) == 1)
    dims = other_dims();
  else if (!dims.empty() && pick(kChoices) == 1)
    dims[bytes_.ConsumeIntegralInRange<std::size_t>(0, dims.size() - 1)] += 1;
  hsize_t count = 1;
  for (hsize_t d : dims)
    count = d == 0 ? 0 : std::min<hsize_t>(count * d, kHugeExtent * kHugeExtent);
  const bool huge = count > kMaxOtherExtent * kMaxOtherExtent * kMaxOtherExtent * kMaxOtherExtent;

  // Element type in the file; values are written as doubles and converted by HDF5.
  hid_t type = H5Tcopy(H5T_IEEE_F64LE);
  bool numeric = true;
  switch (pick(kChoices)) {
    case 1:
      H5Tclose(type);
      type = H5Tcopy(H5T_IEEE_F32LE);
      break;
    case 2:
      H5Tclose(type);
      type = H5Tcopy(H5T_STD_I32LE);
      break;
    case 3:
      H5Tclose(type);
      type = H5Tcopy(H5T_STD_I64BE);
      break;
    case 4:
      H5Tclose(type);
      type = H5Tcopy(H5T_STD_U16LE);
      break;
    case 5:
      H5Tclose(type);
      type = H5Tcopy(H5T_IEEE_F64BE);
      break;
    case 6:
      H5Tclose(type);
      type = string_type(pick(2) == 1, 8);
      numeric = false;
      break;
    case 7:
      H5Tclose(type);
      type = compound_type();
      numeric = false;
      break;
    default:
      break;
  }

  // Storage: contiguous, chunked, chunked and compressed, compact; a huge extent is chunked and
  // never written, so the file claims far more values than it holds.
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  const unsigned layout = huge ? 1 : pick(4);
  std::vector<hsize_t> max_dims = dims;
  if ((layout == 1 || layout == 2) && !dims.empty()) {
    std::vector<hsize_t> chunk(dims.size());
    for (std::size_t d = 0; d < dims.size(); ++d)
      chunk[d] = std::max<hsize_t>(1, std::min<hsize_t>(dims[d], 1 + pick(4)));
    H5Pset_chunk(create, static_cast<int>(chunk.size()), chunk.data());
    if (pick(2) == 1)
      std::fill(max_dims.begin(), max_dims.end(), H5S_UNLIMITED);
    if (layout == 2) {
      H5Pset_shuffle(create);
      H5Pset_deflate(create, 1);
    }
  } else if (layout == 3 && count * 8 < 32000) {
    H5Pset_layout(create, H5D_COMPACT);
  }
  const hid_t space =
      dims.empty() ? H5Screate(H5S_SCALAR)
                   : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data());
  const hid_t dataset =
      keep(H5Dcreate2(location, link.c_str(), type, space, H5P_DEFAULT, create, H5P_DEFAULT));
  H5Pclose(create);
  if (dataset >= 0 && numeric && !huge) {
    values.resize(count, 0.0);
    // A few values changed: each point of the loader's value checks.
    for (unsigned changes = pick(4); changes > 0 && !values.empty(); --changes) {
      double& v = values[bytes_.ConsumeIntegralInRange<std::size_t>(0, values.size() - 1)];
      v = number(v);
    }
    if (!values.empty() && pick(kChoices) != 1)
      H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  H5Sclose(space);
  H5Tclose(type);
  return dataset;
}

void StructuredFile::junk(hid_t location) {
  for (unsigned extra = pick(kChoices); extra > 0 && extra < 4; --extra) {
    const std::string& junk_name =
        names_[bytes_.ConsumeIntegralInRange<std::size_t>(0, names_.size() - 1)];
    switch (pick(3)) {
      case 0:
        any_attribute(location, junk_name);
        break;
      case 1:
        group(location, junk_name);
        break;
      default:
        dataset(location, junk_name, {2}, {1.0, 2.0});
    }
  }
}

std::string StructuredFile::write(InputFile& input) {
  for (hid_t id : open_)
    H5Oclose(id);
  open_.clear();
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size <= 0)
    return "";
  std::vector<std::uint8_t> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file_, image.data(), image.size()) != size)
    return "";
  H5Fclose(file_);
  file_ = -1;
  return input.write(image.data(), image.size());
}

}  // namespace eglider::fuzz
