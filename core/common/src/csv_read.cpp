#include "exo/common/csv_read.hpp"

#include "exo/common/parse_number.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace exo {

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// A field without its surrounding spaces and one pair of double quotes ("12" is 12).
std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      out.push_back(unquote(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

bool parseNumber(std::string_view s, double& v) {
  const auto parsed = exo::parseNumber(s);  // the project's one number parser
  if (parsed) v = *parsed;
  return parsed.has_value();
}

std::string shown(std::string_view s) {
  return quoteExcerpt(s);
}
}  // namespace

CsvReadResult parseCsv(std::string_view text, const std::vector<std::string>& required) {
  CsvReadResult res;
  constexpr std::size_t kMaxErrors = 20;
  std::size_t extra_errors = 0;
  auto error = [&](std::size_t line, const std::string& msg) {
    if (res.errors.size() < kMaxErrors)
      res.errors.push_back("line " + std::to_string(line) + ": " + msg);
    else
      ++extra_errors;
  };
  std::vector<std::size_t> pick;
  bool have_header = false;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  res.columns.assign(required.size(), {});
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line);
    if (!have_header) {
      have_header = true;
      for (auto f : fields) res.header.emplace_back(f);
      for (const auto& name : required) {
        std::size_t found = fields.size();
        for (std::size_t c = 0; c < fields.size(); ++c)
          if (fields[c] == name) found = c;
        if (found == fields.size()) {
          std::string hdr;
          for (auto f : fields) hdr += (hdr.empty() ? "" : ",") + std::string(f);
          error(line_no, "missing column '" + name + "' in the header (found: " + hdr +
                             "); the first line must name the columns");
        }
        pick.push_back(found);
      }
      if (!res.errors.empty()) return res;
      continue;
    }
    if (fields.size() != res.header.size()) {
      error(line_no, std::to_string(fields.size()) + " fields, expected " +
                         std::to_string(res.header.size()) + " as in the header");
      continue;
    }
    std::vector<double> values(fields.size());
    bool ok = true;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (!parseNumber(fields[c], values[c])) {
        error(line_no,
              shown(fields[c]) + " in column '" + res.header[c] + "' is not a finite number");
        ok = false;
      }
    }
    if (!ok) continue;
    for (std::size_t r = 0; r < pick.size(); ++r) res.columns[r].push_back(values[pick[r]]);
    res.lines.push_back(line_no);
  }
  if (!have_header)
    error(1, "the file is empty: expected a header line naming the columns");
  else if (res.lines.empty() && res.errors.empty())
    error(line_no, "no data rows after the header");
  if (extra_errors > 0) res.errors.push_back("... and " + std::to_string(extra_errors) + " more");
  return res;
}

CsvReadResult readCsvFile(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CsvReadResult res;
    res.errors.push_back("cannot read '" + path + "'");
    return res;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseCsv(ss.str(), required);
}

}  // namespace exo
