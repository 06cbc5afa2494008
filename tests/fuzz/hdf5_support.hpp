// What the HDF5 fuzz targets check beyond what they read: that an input,
// accepted or refused, leaves no HDF5 object open.
#pragma once

#include <hdf5.h>

#include "fuzz_support.hpp"

namespace springbok::fuzz {

// Declared first in a target, checks as the input ends that springbok's
// readers closed every identifier they opened, on every path: one left open
// keeps its file open in the library, as it would in a long-running master.
// Datatypes are counted against the count at the start, the library's
// predefined ones being open identifiers too.
class NoHdf5ObjectLeftOpen {
 public:
  NoHdf5ObjectLeftOpen() : datatypes_at_start_(open_count(H5F_OBJ_DATATYPE)) {}
  NoHdf5ObjectLeftOpen(const NoHdf5ObjectLeftOpen&) = delete;
  NoHdf5ObjectLeftOpen& operator=(const NoHdf5ObjectLeftOpen&) = delete;
  ~NoHdf5ObjectLeftOpen() {
    require(open_count(H5F_OBJ_FILE) == 0, "no HDF5 file is left open after an input");
    require(open_count(H5F_OBJ_GROUP | H5F_OBJ_DATASET | H5F_OBJ_ATTR) == 0,
            "no HDF5 group, dataset or attribute is left open after an input");
    require(open_count(H5F_OBJ_DATATYPE) == datatypes_at_start_, "no HDF5 datatype is left open after an input");
  }

 private:
  static ssize_t open_count(unsigned types) { return H5Fget_obj_count(H5F_OBJ_ALL, types); }
  ssize_t datatypes_at_start_;
};

}  // namespace springbok::fuzz
