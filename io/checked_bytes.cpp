#include "io/checked_bytes.hpp"

#include <cstdint>
#include <vector>

#include "io/hdf5_helpers.hpp"
#include "proto/codec.hpp"

namespace springbok::h5 {

void write_checked_bytes(hid_t owner, const char* name, const std::string& bytes, const std::string& encoding,
                         const std::string& path) {
  const std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  write_dataset(owner, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, {data.size()}, data.data(), "bytes", path);
  Hid dataset = checked(H5Dopen2(owner, name, H5P_DEFAULT), H5Dclose, path, std::string("cannot reopen ") + name);
  write_u64(dataset.get(), "fnv1a", proto::fnv1a(bytes), path);
  write_string(dataset.get(), "encoding", encoding, path);
}

CheckedBytes read_checked_bytes(hid_t owner, const char* name) {
  const std::string what = std::string("/") + name;
  if (H5Lexists(owner, name, H5P_DEFAULT) <= 0) return {"", "has no " + what};
  Hid dataset(H5Dopen2(owner, name, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) return {"", what + " is unreadable (" + hdf5_reason() + ")"};
  Hid space(H5Dget_space(dataset.get()), H5Sclose);
  const hssize_t n = space.get() < 0 ? -1 : H5Sget_simple_extent_npoints(space.get());
  if (n < 0) return {"", what + " is unreadable"};
  // its size is the file's word: a damaged one must not be allocated
  hsize_t file_bytes = 0;
  Hid file(H5Iget_file_id(owner), H5Fclose);
  if (file.get() < 0 || H5Fget_filesize(file.get(), &file_bytes) < 0 || static_cast<hsize_t>(n) > file_bytes)
    return {"", what + " says it holds " + std::to_string(n) + " bytes, more than the file's " +
                    std::to_string(file_bytes), true};
  if (const std::string shortfall = storage_shortfall(dataset.get()); !shortfall.empty())
    return {"", what + " " + shortfall, true};
  std::string bytes(static_cast<std::size_t>(n), '\0');
  if (n > 0 && H5Dread(dataset.get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
    return {"", what + " is unreadable (" + hdf5_reason() + ")"};
  const std::optional<std::uint64_t> stored = read_number_attribute<std::uint64_t>(dataset.get(), "fnv1a");
  if (!stored) return {"", what + " has no checksum (its 'fnv1a' attribute)"};
  if (proto::fnv1a(bytes) != *stored) return {"", "its bytes do not match their checksum", true};
  return {std::move(bytes), ""};
}

}  // namespace springbok::h5
