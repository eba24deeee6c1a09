#include "exo/common/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "exo/common/atomic_file.hpp"

namespace exo {
namespace {
// The shortest text that reads back as `v` (std::to_chars: locale-independent); "" for NaN.
std::string cell(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string formatCsv(const CsvTable& table) {
  if (table.header.size() != table.columns.size())
    throw std::invalid_argument("CSV table has " + std::to_string(table.header.size()) +
                                " names for " + std::to_string(table.columns.size()) + " columns");
  const std::size_t rows = table.columns.empty() ? 0 : table.columns.front().size();
  for (const auto& c : table.columns)
    if (c.size() != rows) throw std::invalid_argument("CSV columns differ in length");
  std::string out;
  for (std::size_t c = 0; c < table.header.size(); ++c) out += (c ? "," : "") + table.header[c];
  out += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c) out += ',';
      out += cell(table.columns[c][r]);
    }
    out += '\n';
  }
  return out;
}

void writeCsv(const std::string& path, const CsvTable& table) {
  writeFileAtomic(path, formatCsv(table));
}

}  // namespace exo
