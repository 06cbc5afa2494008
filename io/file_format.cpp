#include "io/file_format.hpp"

#include <hdf5.h>

#include "io/global_heap_check.hpp"
#include "io/hdf5_helpers.hpp"

namespace springbok {

std::optional<std::string> hdf5_file_format(const std::string& path) {
  using h5::Hid;
  h5::quiet_library();  // the caller's message, not HDF5's stack
  std::optional<std::string> format;
  if (H5Fis_hdf5(path.c_str()) > 0) {
    if (!h5::global_heap_problem(path).empty()) return "";   // its texts cannot be read safely
    Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    format = file.get() >= 0 ? h5::read_text_attribute(file.get(), "format").value_or("") : "";
  }
  return format;
}

}  // namespace springbok

namespace springbok {

std::string describe_format(const std::string& format) {
  if (format == kTrajectoryFormat) return "a trajectory (simulate --out)";
  if (format == kRunFormat) return "a run file (evolve --out)";
  if (format == kRunHistoryFormat) return "a run's history (evolve --out)";
  if (format == kMigrantsFormat) return "a split run's migrant file";
  return format.empty() ? "an HDF5 file" : "an HDF5 file of format '" + format + "'";
}

}  // namespace springbok
