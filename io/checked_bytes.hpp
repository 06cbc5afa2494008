// Bytes in an HDF5 dataset with their FNV-1a checksum beside them, so that a
// reader knows them damaged before it decodes them: the run file's checkpoint
// and the migrant files' individuals.
#pragma once

#include <hdf5.h>

#include <string>

namespace springbok::h5 {

// Dataset `name` of `owner`: the bytes, with attributes fnv1a (uint64) and
// encoding (text: what the bytes are).
void write_checked_bytes(hid_t owner, const char* name, const std::string& bytes, const std::string& encoding,
                         const std::string& path);

// The bytes of dataset `name`, or why they cannot be had: "has no /X",
// "/X is unreadable (why)", or damaged: "its bytes do not match their checksum",
// or a size more than the file holds (refused before it is allocated).
struct CheckedBytes {
  std::string bytes;
  std::string problem;   // "" when the bytes are good
  bool damaged = false;  // read, but not what was written
};
CheckedBytes read_checked_bytes(hid_t owner, const char* name);

}  // namespace springbok::h5
