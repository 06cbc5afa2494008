#include "io/file_format.hpp"

#include <hdf5.h>

#include <cstdlib>

namespace springbok {

std::optional<std::string> hdf5_file_format(const std::string& path) {
  H5E_auto2_t handler;
  void* data;
  H5Eget_auto2(H5E_DEFAULT, &handler, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the caller's message, not HDF5's stack
  std::optional<std::string> format;
  if (H5Fis_hdf5(path.c_str()) > 0) {
    format = "";
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file >= 0 && H5Aexists(file, "format") > 0) {
      const hid_t attribute = H5Aopen(file, "format", H5P_DEFAULT);
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, H5T_VARIABLE);
      H5Tset_cset(type, H5T_CSET_UTF8);
      char* text = nullptr;
      if (H5Aread(attribute, type, &text) >= 0 && text != nullptr) {
        *format = text;
        std::free(text);  // the library mallocs variable-length strings
      }
      H5Tclose(type);
      H5Aclose(attribute);
    }
    if (file >= 0) H5Fclose(file);
  }
  H5Eset_auto2(H5E_DEFAULT, handler, data);
  return format;
}

}  // namespace springbok
