// A CSV table written in one go: a header, then rows of cells. Numbers keep
// 17 significant digits, so what the charts and docs read is what was measured.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace springbok::study {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);

  CsvTable& add(std::string cell);
  CsvTable& add(double value);       // "nan", "inf", "-inf" for the non-finite
  void end_row();                    // throws std::logic_error if the row has the wrong width

  // Throws std::runtime_error naming the file when it cannot be written.
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::string> row_;
};

}  // namespace springbok::study
