#include "io/global_heap_check.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace springbok::h5 {

namespace {

// Little-endian fields as the file format stores them.
std::uint64_t le(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}

// A collection at `at`: "GCOL", version 1, 3 reserved bytes, its size (8
// bytes, the header's 16 included), then objects, each a header of index
// (2), reference count (2), 4 reserved bytes and size (8), then its data
// padded to 8 bytes; object 0 is the free space, its size counting its
// header. HDF5 (H5HG__cache_heap_deserialize) steps from one object's header
// to the next by what its size gives, so a step of 0 never ends.
std::string collection_problem(int fd, std::uint64_t at, std::uint64_t file_size) {
  unsigned char header[16];
  if (pread(fd, header, sizeof header, static_cast<off_t>(at)) != static_cast<ssize_t>(sizeof header)) return "";
  if (header[4] != 1) return "";   // not a collection HDF5 reads: it refuses it by its version
  const std::uint64_t size = le(header + 8, 8);
  const std::string where = "its global heap collection at byte " + std::to_string(at);
  if (size < sizeof header || size > file_size - at) return "";   // HDF5 refuses it for its size
  const std::uint64_t end = at + size;
  for (std::uint64_t p = at + sizeof header; p + 16 <= end;) {
    unsigned char object[16];
    if (pread(fd, object, sizeof object, static_cast<off_t>(p)) != static_cast<ssize_t>(sizeof object)) return "";
    const std::uint64_t index = le(object, 2), object_size = le(object + 8, 8);
    const std::uint64_t step = index > 0 ? 16 + ((object_size + 7) & ~std::uint64_t{7}) : object_size;
    if (step == 0 || object_size > size) return where + " is damaged (an object of size " +
                                                 std::to_string(object_size) + " at byte " + std::to_string(p) + ")";
    p += step;
  }
  return "";
}

}  // namespace

std::string global_heap_problem(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "";
  const off_t file_size = lseek(fd, 0, SEEK_END);
  std::vector<unsigned char> buffer(1 << 20);
  std::string problem;
  // each read overlaps the last by 3 bytes, so that no signature is cut in two
  for (off_t from = 0; from < file_size && problem.empty();) {
    const ssize_t n = pread(fd, buffer.data(), buffer.size(), from);
    if (n <= 0) break;
    for (ssize_t k = 0; k + 4 <= n && problem.empty(); ++k)
      if (std::memcmp(buffer.data() + k, "GCOL", 4) == 0)
        problem = collection_problem(fd, static_cast<std::uint64_t>(from + k), static_cast<std::uint64_t>(file_size));
    if (from + n >= file_size) break;
    from += n - 3;
  }
  close(fd);
  return problem;
}

}  // namespace springbok::h5
