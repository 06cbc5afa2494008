// Reads a text attribute of an HDF5 file's root, for tests of what the writers
// record, and overwrites a number attribute, for tests of what the readers refuse.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace test_files {

// The variable-length text attribute `name` of the root of the HDF5 file at
// `path`; "" when the file or the attribute is missing.
inline std::string root_text_attribute(const std::string& path, const char* name) {
  std::string out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return out;
  if (H5Aexists(file, name) > 0) {
    const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    char* text = nullptr;
    if (H5Aread(attribute, type, &text) >= 0 && text != nullptr) {
      out = text;
      std::free(text);  // variable-length strings are malloc'ed by the library
    }
    H5Tclose(type);
    H5Aclose(attribute);
  }
  H5Fclose(file);
  return out;
}

// Overwrites the 32-bit integer attribute `name` of the root of the HDF5 file at `path`.
inline void set_root_int_attribute(const std::string& path, const char* name, std::int32_t value) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_INT32, &value);
  H5Aclose(attribute);
  H5Fclose(file);
}

}  // namespace test_files
