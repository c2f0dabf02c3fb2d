#pragma once
// The stored reference data of the observe tests (tests/unit/observe/data/, written by
// make_autocorrelation_reference.py there): the series as {column: values}, and the reference
// values as {key: value}. One reader for the tests that share these files.
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vibro::observe::reference_data {

inline const std::string kDir = std::string(VIBRO_SOURCE_DIR) + "/tests/unit/observe/data/";

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// {column: values} of a CSV file in the data folder with a header line.
inline std::map<std::string, std::vector<double>> read_columns(const std::string& file) {
  std::ifstream in(kDir + file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  std::map<std::string, std::vector<double>> s;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (std::size_t i = 0; i < names.size(); ++i) s[names[i]].push_back(std::stod(cells[i]));
  }
  return s;
}

inline std::map<std::string, std::vector<double>> read_series() {
  return read_columns("autocorrelation_series.csv");
}

// {key: value} of autocorrelation_reference.csv (two columns, a header line).
inline std::map<std::string, double> read_reference() {
  std::ifstream in(kDir + "autocorrelation_reference.csv");
  std::string line;
  std::getline(in, line);
  std::map<std::string, double> r;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    r[cells.at(0)] = std::strtod(cells.at(1).c_str(), nullptr);
  }
  return r;
}

}  // namespace vibro::observe::reference_data
