#include "study/csv_table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace springbok::study {

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

CsvTable& CsvTable::add(std::string cell) {
  // cells are names and numbers; a comma or quote would need quoting
  if (cell.find_first_of(",\"\n") != std::string::npos) {
    std::string quoted = "\"";
    for (char c : cell) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    cell = quoted + "\"";
  }
  row_.push_back(std::move(cell));
  return *this;
}

CsvTable& CsvTable::add(double value) {
  if (std::isnan(value)) return add(std::string("nan"));
  if (std::isinf(value)) return add(std::string(value > 0 ? "inf" : "-inf"));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return add(std::string(buf));
}

void CsvTable::end_row() {
  if (row_.size() != header_.size())
    throw std::logic_error("CSV row has " + std::to_string(row_.size()) + " cells, the header " +
                           std::to_string(header_.size()));
  rows_.push_back(std::move(row_));
  row_.clear();
}

void CsvTable::write(const std::filesystem::path& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  };
  line(header_);
  for (const auto& r : rows_) line(r);
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace springbok::study
