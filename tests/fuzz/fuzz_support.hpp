// What the fuzz targets share: the invariant check for what a reader
// accepted, and a scratch file through which the file readers get their input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace springbok::fuzz {

// Says which invariant broke, then aborts: libFuzzer keeps the input as a crash.
inline void require(bool holds, std::string_view invariant) {
  if (holds) return;
  std::fprintf(stderr, "invariant broken: %.*s\n", static_cast<int>(invariant.size()), invariant.data());
  std::abort();
}

// A file of this process's own in the temporary folder ($TMPDIR), named
// after the pid so that targets running side by side do not share one.
inline std::string scratch_path(std::string_view name) {
  return (std::filesystem::temp_directory_path() /
          ("springbok_fuzz_" + std::to_string(::getpid()) + "_" + std::string(name)))
      .string();
}

// The input as the file `name`, a new file for every input; its path. A new
// file, not the last one rewritten: HDF5 finds a file it already holds by
// device and inode, so an input written over the inode of one HDF5 kept open
// could be read through that file's state instead of its own bytes.
inline std::string write_scratch(std::string_view name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_path(name);
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  require(static_cast<bool>(out.flush()), "the scratch file can be written");
  return path;
}

}  // namespace springbok::fuzz
