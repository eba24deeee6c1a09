#pragma once
// The wearer flags shared by every command that takes a wearer:
//   --height M --weight KG [--sex m|f] [--table winter|deleva]

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "exo/anthropometry/wearer.hpp"

namespace exo::cli {

struct WearerFlags {
  std::optional<double> height_m;
  std::optional<double> mass_kg;
  std::string sex = "m";
  std::string table = "winter";
  bool given() const { return height_m.has_value() || mass_kg.has_value(); }
};

/// Adds the flags; with `required`, --height and --weight must be given.
void addWearerFlags(CLI::App* cmd, WearerFlags& flags, bool required);

/// The validated wearer (InputError on bad values; a missing height or weight is bad input).
Wearer makeWearerFromFlags(const WearerFlags& flags);

/// The wearer inputs as JSON: {"height_m", "mass_kg", "sex", "table"}.
nlohmann::json wearerInputsJson(const WearerSpec& spec);

}  // namespace exo::cli
