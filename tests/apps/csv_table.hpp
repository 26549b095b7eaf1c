#pragma once
// Reads a CSV file as written by acda (no quoting) into its header and rows of cells, for checking outputs.
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace acda::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// The index of the column `name`; throws std::out_of_range if there is none.
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name)
        return i;
    throw std::out_of_range("no column " + name);
  }
  const std::string& cell(std::size_t row, const std::string& name) const {
    return rows.at(row).at(column(name));
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(cell(row, name)); }
};

inline std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',')
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}

inline CsvTable read_csv(const std::string& text) {
  CsvTable table;
  std::istringstream lines(text);
  std::string line;
  if (std::getline(lines, line))
    table.header = split_cells(line);
  while (std::getline(lines, line))
    table.rows.push_back(split_cells(line));
  return table;
}

/// A CSV without the columns that are wall times (they differ from run to run).
inline std::string without_time_columns(const std::string& text) {
  CsvTable table = read_csv(text);
  std::string kept;
  for (std::size_t r = 0; r <= table.rows.size(); ++r) {
    const auto& cells = r == 0 ? table.header : table.rows[r - 1];
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (table.header[c].find("time") == std::string::npos || table.header[c] == "time_s")
        kept += cells[c] + ",";
    kept += "\n";
  }
  return kept;
}

}  // namespace acda::test
