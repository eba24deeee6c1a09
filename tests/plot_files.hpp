#pragma once
// Reading an exported plot back with each format's own reader (issue 10): the SVG through
// QXmlStreamReader, the PNG through QImage, the PDF through poppler's pdfinfo, the CSV by a
// plain parser of its own (an empty cell is NaN), shared by the CLI and the studio tests.

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QXmlStreamReader>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace plot_files {

/// What an SVG draws: the most points in one <path> (numbers in `d` / 2) or <polyline>, the
/// points of all of them together (a chart may draw a curve as one polyline per segment), the
/// <rect>s; `parsed` false when the file is not well-formed XML with an <svg> root.
struct SvgShapes {
  bool parsed = false;
  int longest = 0;
  int total = 0;
  int rects = 0;
};

inline SvgShapes readSvg(const QString& path) {
  SvgShapes out;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return out;
  QXmlStreamReader xml(&f);
  bool root = false;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    if (!root) {
      if (xml.name() != QLatin1String("svg")) return out;
      root = true;
    }
    if (xml.name() == QLatin1String("rect")) ++out.rects;
    const bool is_path = xml.name() == QLatin1String("path");
    if (!is_path && xml.name() != QLatin1String("polyline")) continue;
    QString d = xml.attributes().value(QLatin1String(is_path ? "d" : "points")).toString();
    for (QChar& c : d)
      if (!(c.isDigit() || c == '.' || c == '-' || c == 'e')) c = ' ';
    const int points = static_cast<int>(d.split(' ', Qt::SkipEmptyParts).size() / 2);
    out.longest = std::max(out.longest, points);
    out.total += points;
  }
  out.parsed = root && !xml.hasError();
  return out;
}

/// The PNG's size in pixels (invalid when QImage cannot read it).
inline QSize pngSize(const QString& path) {
  QImage image;
  return image.load(path, "PNG") ? image.size() : QSize();
}

/// The page count pdfinfo reports: 0 when it cannot read the file, -1 when pdfinfo is missing.
inline int pdfPages(const QString& path) {
  if (QStandardPaths::findExecutable("pdfinfo").isEmpty()) return -1;
  QProcess p;
  p.start("pdfinfo", {path});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return 0;
  for (const QString& line : QString::fromUtf8(p.readAllStandardOutput()).split('\n'))
    if (line.startsWith("Pages:")) return line.mid(6).trimmed().toInt();
  return 0;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  ///< columns[c][row]; an empty cell is NaN
};

inline std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

/// The CSV at `path`; an empty table when the file is missing. A malformed number is NaN too
/// (and then fails the comparison it takes part in).
inline Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  csv.header = splitCells(line);
  csv.columns.resize(csv.header.size());
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCells(line);
    for (std::size_t c = 0; c < csv.columns.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (c < cells.size() && !cells[c].empty()) {
        const char* end = cells[c].data() + cells[c].size();
        const auto r = std::from_chars(cells[c].data(), end, v);  // not the locale's
        if (r.ec != std::errc{} || r.ptr != end) v = std::numeric_limits<double>::quiet_NaN();
      }
      csv.columns[c].push_back(v);
    }
  }
  return csv;
}

/// True when `a` and `b` agree within `rel` of the larger magnitude (or 1e-12 absolute near 0).
inline bool closeRel(double a, double b, double rel = 1e-9) {
  return std::abs(a - b) <= std::max(rel * std::max(std::abs(a), std::abs(b)), 1e-12);
}

}  // namespace plot_files
