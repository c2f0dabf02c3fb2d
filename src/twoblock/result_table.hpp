#pragma once
// A small column-oriented table: what a twoblock job produces and the writers consume.
#include <ostream>
#include <string>
#include <vector>

namespace vibro::twoblock {

struct TableColumn {
  std::string name;
  bool is_text = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

class ResultTable {
 public:
  // Declares the columns, in order; a name starting with '$' marks a text column.
  explicit ResultTable(const std::vector<std::string>& names);
  // Appends one row: numbers and texts fill the numeric and text columns in declaration order.
  void add_row(const std::vector<double>& numbers, const std::vector<std::string>& texts = {});
  std::size_t rows() const { return rows_; }
  const std::vector<TableColumn>& columns() const { return columns_; }
  const TableColumn& column(const std::string& name) const;

 private:
  std::vector<TableColumn> columns_;
  std::size_t rows_ = 0;
};

// Writes the table as CSV (header line, then one line per row; numbers in the shortest form that
// round-trips).
void write_csv(const ResultTable& table, std::ostream& out);

// Writes the table as CSV to `path` atomically: a temporary file next to it, renamed when
// complete, so that a failure never leaves a partial file under the final name.
void write_csv_atomically(const ResultTable& table, const std::string& path);

}  // namespace vibro::twoblock
