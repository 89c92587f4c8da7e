#pragma once
// Reads back, in tests, the CSV that the TORCS import writes (assets/track_import/
// tumftm_csv_writer.h): the six-column TUMFTM header, then numbers. Strict on purpose: a test
// of the writer must see what a reader would.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "assets/track_import/tumftm_csv_writer.h"

namespace redline::test {

struct TumftmCsv {
  std::string header;
  std::vector<TumftmCsvRow> rows;
  int bad_line = 0;  ///< The first line that is not six numbers; 0 when none.
};

inline TumftmCsv readTumftmCsv(const std::filesystem::path& path) {
  TumftmCsv out;
  std::ifstream in(path);
  std::getline(in, out.header);
  std::string line;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    double v[6];
    std::istringstream fields(line);
    std::string cell;
    int k = 0;
    for (; k < 6 && std::getline(fields, cell, ','); ++k) {
      char* end = nullptr;
      v[k] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size()) break;
    }
    if (k != 6 || std::getline(fields, cell, ',')) {
      if (out.bad_line == 0) out.bad_line = number;
      continue;
    }
    out.rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return out;
}

}  // namespace redline::test
