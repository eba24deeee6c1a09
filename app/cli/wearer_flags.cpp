#include "wearer_flags.hpp"

#include "exo/common/check.hpp"

namespace exo::cli {

void addWearerFlags(CLI::App* cmd, WearerFlags& flags, bool required) {
  auto* h = cmd->add_option("--height", flags.height_m, "Wearer stature (m), 1.20-2.30");
  auto* w = cmd->add_option("--weight", flags.mass_kg, "Wearer body mass (kg), 30-250");
  if (required) {
    h->required();
    w->required();
  }
  cmd->add_option("--sex", flags.sex, "Sex for the segment table: m or f")->capture_default_str();
  cmd->add_option("--table", flags.table, "Segment table: winter (default) or deleva")
      ->capture_default_str();
}

Wearer makeWearerFromFlags(const WearerFlags& flags) {
  if (!flags.height_m)
    throw InputError("height_m", "stature (--height) is missing: give it in metres, 1.2 to 2.3");
  if (!flags.mass_kg)
    throw InputError("mass_kg", "body mass (--weight) is missing: give it in kg, 30 to 250");
  WearerSpec spec;
  spec.height_m = *flags.height_m;
  spec.mass_kg = *flags.mass_kg;
  spec.sex = parseSex(flags.sex);
  spec.table = parseSegmentTableId(flags.table);
  return makeWearer(spec);
}

nlohmann::json wearerInputsJson(const WearerSpec& spec) {
  return {{"height_m", spec.height_m},
          {"mass_kg", spec.mass_kg},
          {"sex", toString(spec.sex)},
          {"table", toString(spec.table)}};
}

}  // namespace exo::cli
