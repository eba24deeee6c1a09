#include "output.hpp"

#include <cstdio>
#include <iostream>

namespace exo::cli {

void addOutputFlags(CLI::App* cmd, OutputFlags& flags) {
  cmd->add_flag("--json", flags.json, "Print one JSON object instead of text");
  cmd->add_option("--csv", flags.csv_path, "Also write the table to this CSV file")
      ->type_name("FILE");
}

void printJson(const nlohmann::json& j) {
  std::cout << j.dump(2) << '\n';
}

void writeCsvIfAsked(const OutputFlags& flags, const CsvTable& table) {
  if (flags.csv_path.empty()) return;
  writeCsv(flags.csv_path, table);
  if (!flags.json)
    std::cout << "Wrote " << table.columns.front().size() << " rows to " << flags.csv_path << '\n';
}

void printInputWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
}

nlohmann::json toJsonArray(const std::vector<double>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (double v : values) a.push_back(v);
  return a;
}

}  // namespace exo::cli
