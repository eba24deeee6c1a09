#pragma once
// Output conventions shared by every CLI command: human-readable text by default; --json prints
// one JSON object (inputs echoed, results, units in the keys); --csv FILE writes the command's
// table atomically. See docs/cli.md.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exo/common/csv.hpp"

namespace exo::cli {

struct OutputFlags {
  bool json = false;
  std::string csv_path;  ///< empty = no CSV
};

/// Adds --json and --csv FILE to `cmd`.
void addOutputFlags(CLI::App* cmd, OutputFlags& flags);

/// Prints `j` as one JSON object on stdout.
void printJson(const nlohmann::json& j);

/// Writes `table` to flags.csv_path when given; in text mode says where it went.
void writeCsvIfAsked(const OutputFlags& flags, const CsvTable& table);

/// Prints each warning about an input file as "warning: ..." on stderr (in text and JSON mode
/// alike, so that stdout stays the result: docs/cli.md).
void printInputWarnings(const std::vector<std::string>& warnings);

/// A column as a JSON array.
nlohmann::json toJsonArray(const std::vector<double>& values);

}  // namespace exo::cli
