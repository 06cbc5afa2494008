#include "io/hdf5_tables.hpp"

namespace springbok::h5 {

namespace {

struct Opened {
  Hid dataset, space;
  std::vector<hsize_t> dims;
};

Opened open_table(hid_t owner, const char* name, const std::string& path) {
  const std::string what = std::string("cannot open table ") + name;
  Opened t;
  t.dataset = checked(H5Dopen2(owner, name, H5P_DEFAULT), H5Dclose, path, what);
  if (const std::string shortfall = storage_shortfall(t.dataset.get()); !shortfall.empty())
    fail(path, std::string("table ") + name + " " + shortfall);
  t.space = checked(H5Dget_space(t.dataset.get()), H5Sclose, path, what);
  const int rank = H5Sget_simple_extent_ndims(t.space.get());
  if (rank < 1 || rank > 2) fail(path, std::string("table ") + name + " is not one of rows");
  t.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(t.space.get(), t.dims.data(), nullptr);
  return t;
}

// The rows [first, first + count) of `t` selected in its file space, and a
// memory space of their shape.
Hid select_rows(Opened& t, hsize_t first, hsize_t count, const std::string& path, const std::string& what) {
  std::vector<hsize_t> start(t.dims.size(), 0), shape = t.dims;
  start[0] = first, shape[0] = count;
  check(H5Sselect_hyperslab(t.space.get(), H5S_SELECT_SET, start.data(), nullptr, shape.data(), nullptr), path,
        what);
  return checked(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, path, what);
}

}  // namespace

void create_table(hid_t owner, const char* name, hid_t file_type, hsize_t columns, hsize_t chunk_rows,
                  const char* units, const std::string& path) {
  const std::string what = std::string("cannot create table ") + name;
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{chunk_rows};
  if (columns) dims.push_back(columns), max.push_back(columns), chunk.push_back(columns);
  Hid space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), H5Sclose, path,
                      what);
  Hid properties = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
  check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()), path, what);
  Hid dataset = checked(H5Dcreate2(owner, name, file_type, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                        H5Dclose, path, what);
  write_string(dataset.get(), "units", units, path);
}

hsize_t table_rows(hid_t owner, const char* name, const std::string& path) {
  return open_table(owner, name, path).dims[0];
}

void append_rows(hid_t owner, const char* name, hid_t memory_type, hsize_t rows, const void* data,
                 const std::string& path) {
  if (rows == 0) return;
  const std::string what = std::string("cannot append to table ") + name;
  Opened t = open_table(owner, name, path);
  const hsize_t first = t.dims[0];
  t.dims[0] += rows;
  check(H5Dset_extent(t.dataset.get(), t.dims.data()), path, what);
  t.space = checked(H5Dget_space(t.dataset.get()), H5Sclose, path, what);
  Hid memory = select_rows(t, first, rows, path, what);
  check(H5Dwrite(t.dataset.get(), memory_type, memory.get(), t.space.get(), H5P_DEFAULT, data), path, what);
}

void cut_rows(hid_t owner, const char* name, hsize_t rows, const std::string& path) {
  Opened t = open_table(owner, name, path);
  if (t.dims[0] == rows) return;
  t.dims[0] = rows;
  check(H5Dset_extent(t.dataset.get(), t.dims.data()), path, std::string("cannot cut table ") + name);
}

void read_rows(hid_t owner, const char* name, hid_t memory_type, hsize_t first, hsize_t count, hsize_t columns,
               void* out, const std::string& path) {
  const std::string what = std::string("cannot read table ") + name;
  Opened t = open_table(owner, name, path);
  const hsize_t has_columns = t.dims.size() == 2 ? t.dims[1] : 0;
  if (has_columns != columns)
    fail(path, std::string("table ") + name + " has " + std::to_string(has_columns) + " columns, not " +
                   std::to_string(columns));
  // first + count may wrap around
  if (count > t.dims[0] || first > t.dims[0] - count)
    fail(path, std::string("table ") + name + " has " + std::to_string(t.dims[0]) + " rows, fewer than the " +
                   std::to_string(count) + " from row " + std::to_string(first) + " asked for");
  if (count == 0) return;
  Hid memory = select_rows(t, first, count, path, what);
  check(H5Dread(t.dataset.get(), memory_type, memory.get(), t.space.get(), H5P_DEFAULT, out), path, what);
}

}  // namespace springbok::h5
