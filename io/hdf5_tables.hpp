// Growing HDF5 tables: chunked datasets of rows (one-dimensional, or rows of
// a fixed number of columns) that are appended to and cut back in place, so
// adding a row costs the same however many there are. Failures throw
// std::runtime_error naming the file, as hdf5_helpers.hpp's do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5_helpers.hpp"

namespace springbok::h5 {

// An empty table `name` of `columns` columns per row (0: one value per row),
// stored in chunks of `chunk_rows` rows, with a "units" attribute. Stored as
// is, not deflated: a deflated chunk rewritten by an append moves, and the
// place it left is lost to the file once it is closed.
void create_table(hid_t owner, const char* name, hid_t file_type, hsize_t columns, hsize_t chunk_rows,
                  const char* units, const std::string& path);

hsize_t table_rows(hid_t owner, const char* name, const std::string& path);

// Appends `rows` rows of `memory_type` from `data` (rows x columns values).
void append_rows(hid_t owner, const char* name, hid_t memory_type, hsize_t rows, const void* data,
                 const std::string& path);

template <class T>
void append_rows(hid_t owner, const char* name, const std::vector<T>& values, hsize_t columns,
                 const std::string& path) {
  append_rows(owner, name, memory_type<T>(), values.size() / (columns ? columns : 1), values.data(), path);
}

// Keeps the first `rows` rows.
void cut_rows(hid_t owner, const char* name, hsize_t rows, const std::string& path);

// Rows [first, first + count) of a table of `columns` columns (0: one value
// per row) into `out` (count x columns values). Fails, before reading, when
// the table is of another shape or has fewer rows: a damaged file's table
// must not write past `out`.
void read_rows(hid_t owner, const char* name, hid_t memory_type, hsize_t first, hsize_t count, hsize_t columns,
               void* out, const std::string& path);

template <class T>
std::vector<T> read_rows(hid_t owner, const char* name, hsize_t first, hsize_t count, hsize_t columns,
                         const std::string& path) {
  std::vector<T> values(count * (columns ? columns : 1));
  read_rows(owner, name, memory_type<T>(), first, count, columns, values.data(), path);
  return values;
}

}  // namespace springbok::h5
