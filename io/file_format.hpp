// What kind of file a path holds, before a reader commits to it.
#pragma once

#include <optional>
#include <string>

namespace springbok {

// The root's "format" attribute of an HDF5 file ("springbok-trajectory",
// "springbok-run"; "" when it has none); nullopt when the file is not HDF5.
std::optional<std::string> hdf5_file_format(const std::string& path);

}  // namespace springbok
