// Small RAII and error helpers over HDF5's C API, shared by the trajectory
// writer and the run file. Every failure throws std::runtime_error with the
// file's path, what was being done, and HDF5's own most specific reason.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/build_info.hpp"

namespace springbok::h5 {

// Owns one HDF5 id and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);

  Hid() = default;
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Hid(Hid&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Hid& operator=(Hid&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() { reset(); }

  hid_t get() const { return id_; }

  // Closes now; false when HDF5 reported a failure (for the file: its last writes).
  bool reset() {
    bool ok = true;
    if (id_ >= 0) ok = closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// A file error's description holds errno's text among a dozen fields
// ("... errno = 28, error message = 'No space left on device', buf = ..."):
// that text alone is the reason a user reads.
inline herr_t keep_innermost(unsigned depth, const H5E_error2_t* error, void* out) {
  if (depth != 0 || !error->desc) return 0;
  std::string desc = error->desc;
  const std::string marker = "error message = '";
  if (const auto at = desc.find(marker); at != std::string::npos) {
    const auto end = desc.find('\'', at + marker.size());
    if (end != std::string::npos) desc = desc.substr(at + marker.size(), end - at - marker.size());
  }
  *static_cast<std::string*>(out) = desc;
  return 0;
}

// The most specific message on HDF5's error stack (it carries errno's text for
// file errors), then clears the stack.
inline std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  std::string message = path + ": " + what;
  if (const std::string reason = hdf5_reason(); !reason.empty()) message += " (" + reason + ")";
  throw std::runtime_error(message);
}

inline Hid checked(hid_t id, Hid::Closer closer, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return Hid(id, closer);
}

// Silences HDF5's printing of its error stack for the rest of the process:
// the callers report errors in their own words (hdf5_reason() still reads
// the stack). Not restored on the way out: HDF5 1.10.8 keeps some of what it
// allocated for an object header that failed its checksum (with no
// identifier of springbok's open: tests/io/run_file_damage_test.cpp counts
// them), and at exit, unable to free it, prints "HDF5: infinite loop closing
// library" and a line of its interfaces' names to stderr, but only when an
// error handler is set. A damaged file's only message is then springbok's.
inline void quiet_library() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

inline void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) fail(path, what);
}

// ---------------------------------------------------------------------------
// types

// The HDF5 types of a T: little-endian in the file, native in memory.
template <class T>
hid_t file_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_STD_U64LE;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_STD_U32LE;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
  else {
    static_assert(std::is_same_v<T, std::int32_t>);
    return H5T_STD_I32LE;
  }
}

template <class T>
hid_t memory_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else {
    static_assert(std::is_same_v<T, std::int32_t>);
    return H5T_NATIVE_INT32;
  }
}

// ---------------------------------------------------------------------------
// attributes

inline void write_attribute(hid_t owner, const char* name, hid_t file_type, hid_t memory_type,
                     const std::vector<hsize_t>& dims, const void* value, const std::string& path) {
  const std::string what = std::string("cannot write attribute ") + name;
  Hid space = dims.empty()
                  ? checked(H5Screate(H5S_SCALAR), H5Sclose, path, what)
                  : checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                            H5Sclose, path, what);
  Hid attribute = checked(H5Acreate2(owner, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                          H5Aclose, path, what);
  check(H5Awrite(attribute.get(), memory_type, value), path, what);
}

// Variable-length UTF-8: no size limit (the text lives in the global heap, not in
// the 64 KiB object header) and h5py reads it back as str.
inline void write_string(hid_t owner, const char* name, const std::string& value,
                  const std::string& path) {
  Hid type = checked(H5Tcopy(H5T_C_S1), H5Tclose, path, "cannot make a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), path, "cannot make a string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "cannot make a string type");
  const char* text = value.c_str();
  write_attribute(owner, name, type.get(), type.get(), {}, &text, path);
}

// The variable-length text attribute `name` of `owner`; nullopt when it has
// none or it is not a variable-length text.
inline std::optional<std::string> read_text_attribute(hid_t owner, const char* name) {
  if (H5Aexists(owner, name) <= 0) return std::nullopt;
  Hid attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  Hid stored(H5Aget_type(attribute.get()), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) <= 0) return std::nullopt;
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  char* text = nullptr;
  if (H5Aread(attribute.get(), type.get(), &text) < 0) return std::nullopt;
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

// The build that writes the file (core/build_info.hpp), as text attributes
// springbok_version, springbok_commit, springbok_build_type, springbok_compiler
// and springbok_simd (the target the process steps on).
inline void write_build_attributes(hid_t owner, const std::string& path) {
  for (const BuildField& f : build_fields(default_simd_target()))
    write_string(owner, ("springbok_" + std::string(f.name)).c_str(), f.value, path);
}

inline void write_double(hid_t owner, const char* name, double value, const std::string& path) {
  write_attribute(owner, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &value, path);
}

inline void write_int(hid_t owner, const char* name, std::int32_t value, const std::string& path) {
  write_attribute(owner, name, H5T_STD_I32LE, H5T_NATIVE_INT32, {}, &value, path);
}

inline void write_u64(hid_t owner, const char* name, std::uint64_t value, const std::string& path) {
  write_attribute(owner, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {}, &value, path);
}

// The number attribute `name` of `owner` as a T; nullopt when it has none or
// it cannot be read as one.
template <class T>
std::optional<T> read_number_attribute(hid_t owner, const char* name) {
  if (H5Aexists(owner, name) <= 0) return std::nullopt;
  Hid attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  T value{};
  if (attribute.get() < 0 || H5Aread(attribute.get(), memory_type<T>(), &value) < 0) return std::nullopt;
  return value;
}

// A new file at `file_path` (replacing any) for `path` (the file it will
// become), its root saying what it is: attributes format and format_version.
// In HDF5 1.8's format, not 1.0's: its superblock, object headers, groups and
// B-trees carry checksums, so a damaged file is refused by HDF5 with an error
// where the older structures would be followed into a crash or an endless
// loop (as fuzzing found); HDF5 1.8 and later, h5py among them, read it.
inline Hid create_file(const std::string& file_path, const std::string& path, const char* format,
                       std::int32_t version) {
  Hid access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), path, "cannot set the file format");
  Hid file = checked(H5Fcreate(file_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose, path,
                     "cannot create " + file_path);
  write_string(file.get(), "format", format, path);
  write_int(file.get(), "format_version", version, path);
  return file;
}

// The text, or number, attribute a reader needs: `refuse(what)`, which
// throws, is called when it is missing or of another type.
template <class Refuse>
std::string required_text(hid_t owner, const char* name, Refuse&& refuse) {
  if (H5Aexists(owner, name) <= 0) refuse(std::string("has no '") + name + "' attribute");
  std::optional<std::string> value = read_text_attribute(owner, name);
  if (!value) refuse(std::string("attribute '") + name + "' is not a text");
  return *value;
}

template <class T, class Refuse>
T required_number(hid_t owner, const char* name, Refuse&& refuse) {
  if (H5Aexists(owner, name) <= 0) refuse(std::string("has no '") + name + "' attribute");
  const std::optional<T> value = read_number_attribute<T>(owner, name);
  if (!value) refuse(std::string("attribute '") + name + "' is not a number");
  return *value;
}

// ---------------------------------------------------------------------------
// datasets

// Writes a fixed-size dataset in one go.
inline void write_dataset(hid_t owner, const char* name, hid_t file_type, hid_t memory_type,
                   const std::vector<hsize_t>& dims, const void* data, const char* units,
                   const std::string& path) {
  const std::string what = std::string("cannot write dataset ") + name;
  Hid space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                      H5Sclose, path, what);
  Hid dataset = checked(H5Dcreate2(owner, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                   H5P_DEFAULT),
                        H5Dclose, path, what);
  if (H5Sget_simple_extent_npoints(space.get()) > 0)
    check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, what);
  write_string(dataset.get(), "units", units, path);
}

// Why `dataset` cannot be read whole from what it stores, or "" when it can:
// HDF5 1.10 reads a compact dataset out of a buffer the size its layout
// message gives, past that buffer's end when a damaged message gives less
// than the values take (found by fuzzing). springbok writes its tables in
// chunks, read from the file chunk by chunk, and its other datasets whole.
inline std::string storage_shortfall(hid_t dataset) {
  const Hid properties(H5Dget_create_plist(dataset), H5Pclose);
  const H5D_layout_t layout = properties.get() < 0 ? H5D_LAYOUT_ERROR : H5Pget_layout(properties.get());
  if (layout == H5D_CHUNKED) return "";
  const Hid space(H5Dget_space(dataset), H5Sclose), type(H5Dget_type(dataset), H5Tclose);
  const hssize_t values = space.get() < 0 ? -1 : H5Sget_simple_extent_npoints(space.get());
  const std::size_t value_bytes = type.get() < 0 ? 0 : H5Tget_size(type.get());
  if (layout == H5D_LAYOUT_ERROR || values < 0 || value_bytes == 0) return "has an unreadable layout, shape or type";
  const hsize_t stored = H5Dget_storage_size(dataset);
  if (static_cast<hsize_t>(values) > stored / value_bytes)
    return "stores " + std::to_string(stored) + " bytes, fewer than its " + std::to_string(values) + " values of " +
           std::to_string(value_bytes) + " bytes take";
  return "";
}

}  // namespace springbok::h5
