#pragma once
// A CSV file the programs write (trace.csv, sweep.csv) read back as text fields, by column name.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace needlesteer::testing {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) {
      throw std::runtime_error("no column " + name);
    }
    return static_cast<std::size_t>(at - header.begin());
  }
};

inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) {
    fields.push_back(field);
  }
  return fields;
}

inline CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  CsvTable table;
  std::string line;
  if (std::getline(in, line)) {
    table.header = csv_fields(line);
  }
  while (std::getline(in, line)) {
    table.rows.push_back(csv_fields(line));
  }
  return table;
}

}  // namespace needlesteer::testing
