#include "twoblock/result_table.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace vibro::twoblock {

ResultTable::ResultTable(const std::vector<std::string>& names) {
  for (const auto& n : names) {
    TableColumn c;
    c.is_text = !n.empty() && n[0] == '$';
    c.name = c.is_text ? n.substr(1) : n;
    columns_.push_back(c);
  }
}

void ResultTable::add_row(const std::vector<double>& numbers,
                          const std::vector<std::string>& texts) {
  std::size_t i_num = 0, i_text = 0;
  for (auto& c : columns_) {
    if (c.is_text) {
      if (i_text >= texts.size()) throw std::logic_error("ResultTable: too few text values");
      c.texts.push_back(texts[i_text++]);
    } else {
      if (i_num >= numbers.size()) throw std::logic_error("ResultTable: too few numeric values");
      c.numbers.push_back(numbers[i_num++]);
    }
  }
  if (i_num != numbers.size() || i_text != texts.size()) {
    throw std::logic_error("ResultTable: row has more values than columns");
  }
  ++rows_;
}

const TableColumn& ResultTable::column(const std::string& name) const {
  for (const auto& c : columns_) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("ResultTable: no column " + name);
}

void write_csv(const ResultTable& table, std::ostream& out) {
  const auto& cols = table.columns();
  for (std::size_t j = 0; j < cols.size(); ++j) out << (j ? "," : "") << cols[j].name;
  out << "\n";
  for (std::size_t i = 0; i < table.rows(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j) {
      if (j) out << ",";
      if (cols[j].is_text) {
        out << cols[j].texts[i];
      } else if (!std::isfinite(cols[j].numbers[i])) {
        // A value the row does not have (energy_analytic of Hertz springs: no closed form; the
        // CLI refuses every other non-finite result) is an empty cell, which readers such as
        // pandas take as missing, rather than the text "nan".
      } else {
        // Shortest text that reads back as the same double.
        char buf[32];
        const auto res = std::to_chars(buf, buf + sizeof buf, cols[j].numbers[i]);
        out.write(buf, res.ptr - buf);
      }
    }
    out << "\n";
  }
}

void write_csv_atomically(const ResultTable& table, const std::string& path) {
  const std::filesystem::path final_path(path);
  std::filesystem::path tmp = final_path;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw RuntimeFailure("cannot open '" + tmp.string() + "' for writing");
    write_csv(table, out);
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw RuntimeFailure("writing '" + tmp.string() + "' failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw RuntimeFailure("cannot rename '" + tmp.string() + "' to '" + path + "': " + ec.message());
  }
}

}  // namespace vibro::twoblock
