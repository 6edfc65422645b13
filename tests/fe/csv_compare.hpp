// Comparing the CSV files of two shearband-fe runs, column by column.
#pragma once
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fe/spawn.hpp"

namespace gt::fe::test {

inline std::vector<std::vector<double>> read_numbers(const std::filesystem::path& p) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ','))  // the text column (control) is not compared: read as 0
      r.push_back(cell == "null" ? NAN : (cell.find_first_of("0123456789") == std::string::npos ? 0.0 : std::stod(cell)));
    rows.push_back(r);
  }
  return rows;
}

// The largest difference per column, relative to the column's largest magnitude.
inline double worst_relative(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                      const std::vector<size_t>& skip) {
  REQUIRE(a.size() == b.size());
  REQUIRE(!a.empty());
  double worst = 0;
  for (size_t c = 0; c < a[0].size(); ++c) {
    bool skipped = false;
    for (size_t s : skip) skipped |= s == c;
    if (skipped) continue;
    double scale = 0, diff = 0;
    for (size_t r = 0; r < a.size(); ++r) {
      scale = std::max(scale, std::abs(a[r][c]));
      diff = std::max(diff, std::abs(a[r][c] - b[r][c]));
    }
    if (scale > 0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

}  // namespace gt::fe::test
