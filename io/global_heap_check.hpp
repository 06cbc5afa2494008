// A check HDF5 1.10.8 does not make: its global heap, where the files'
// variable-length texts (every text attribute springbok writes) live, carries
// no checksum, and a collection whose object sizes were damaged to zero
// makes HDF5 walk it forever when a text is read (zeroed blocks of a run file
// hung `springbok inspect` so). This walks every collection of a file as
// HDF5 would, before HDF5 is let near it.
#pragma once

#include <string>

namespace springbok::h5 {

// "" when every global heap collection of the file at `path` ends (or the
// file cannot be read: its opening says why), else what is wrong with the
// first that does not, naming its place in the file. Reads the whole file.
std::string global_heap_problem(const std::string& path);

}  // namespace springbok::h5
