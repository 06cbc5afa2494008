// What kind of file a path holds, before a reader commits to it, and the
// names of the kinds springbok writes (each file's root "format" attribute).
#pragma once

#include <optional>
#include <string>

namespace springbok {

inline constexpr const char* kTrajectoryFormat = "springbok-trajectory";   // simulate --out
inline constexpr const char* kRunFormat = "springbok-run";                 // evolve --out: checkpoint
inline constexpr const char* kRunHistoryFormat = "springbok-run-history";  // evolve --out: RUN.history.h5
inline constexpr const char* kMigrantsFormat = "springbok-migrants";      // a split run's migrants

// The root's "format" attribute of an HDF5 file (one of the above, or another
// program's; "" when it has none); nullopt when the file is not HDF5.
std::optional<std::string> hdf5_file_format(const std::string& path);

// "a trajectory (simulate --out)" for a format above, "an HDF5 file of
// format 'F'" for another, "an HDF5 file" for none.
std::string describe_format(const std::string& format);

}  // namespace springbok
