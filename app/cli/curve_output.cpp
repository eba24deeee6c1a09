// The JSON and text of `exostudio-cli curve` (curve_output.hpp).

#include "curve_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/assist_fraction.hpp"

namespace exo::cli {
namespace {

nlohmann::json curveMetricsJson(const torque::Metrics& metrics) {
  nlohmann::json zones = nlohmann::json::array();
  for (const auto& z : metrics.zones)
    zones.push_back(
        {{"kind", z.kind}, {"from_deg", radToDeg(z.from_rad)}, {"to_deg", radToDeg(z.to_rad)}});
  return {
      {"peak_torque_Nm", metrics.peak.torque_Nm},
      {"pata_deg", radToDeg(metrics.peak.angle_rad)},
      {"critical_angle_deg", metrics.critical_rad ? nlohmann::json(radToDeg(*metrics.critical_rad))
                                                  : nlohmann::json(nullptr)},
      {"zones", zones},
      {"max_energy_J", metrics.max_energy_J}};
}

nlohmann::json curveSensitivitiesJson(const CurveOutcome& o) {
  const auto& metas = o.c.mech->params();
  const auto& sens = o.sens;
  nlohmann::json sj = nlohmann::json::array();
  for (std::size_t i = 0; i < sens.size(); ++i) {
    const double scale = metas[i].unit.scale;  // display units per SI unit
    auto opt = [&](const std::optional<double>& v, double factor) {
      return v ? nlohmann::json(*v * factor) : nlohmann::json(nullptr);
    };
    sj.push_back({{"key", sens[i].key},
                  {"unit", metas[i].unit.symbol},
                  {"dpeak_Nm_per_unit", opt(sens[i].dpeak_Nm, 1.0 / scale)},
                  {"dpata_deg_per_unit", opt(sens[i].dpata_rad, radToDeg(1.0) / scale)},
                  {"central", sens[i].central}});
  }
  return sj;
}

// The wearer's side of the JSON: the load and assist fraction columns, the parts, the target.
void addCurveWearerJson(nlohmann::json& j, const CurveOutcome& o) {
  const Wearer& wearer = *o.wearer;
  const LoadCase& load = o.load;
  j["curve"]["load_Nm"] = toJsonArray(o.load_curve);
  nlohmann::json fr = nlohmann::json::array();
  for (const auto& v : o.fraction) fr.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
  j["curve"]["assist_fraction"] = fr;
  j["device_parts"] = partEffectsJson(wearer, load);
  const double load_at_pata = calcLoadTorque(wearer, load, o.metrics.peak.angle_rad);
  const double peak_load =
      o.load_curve.empty() ? 0.0 : *std::max_element(o.load_curve.begin(), o.load_curve.end());
  const std::optional<double> at_pata =
      torque::calcAssistFractionAt(o.metrics.peak.torque_Nm, load_at_pata, peak_load);
  j["wearer"] = {
      {"target_torque_Nm", calcAssistTarget(wearer, {false, 0.0, load.device_masses})},
      {"load_at_pata_Nm", load_at_pata},
      {"assist_fraction_at_pata", at_pata ? nlohmann::json(*at_pata) : nlohmann::json(nullptr)}};
}

// The parameters, the metrics and the sensitivities (per display unit).
void printCurveMetrics(const CurveOutcome& o) {
  const Configured& c = o.c;
  const torque::Metrics& metrics = o.metrics;
  const auto& metas = c.mech->params();
  std::cout << c.mech->title() << "\nPreset " << c.preset.name << ": " << c.preset.title << "\n\n";
  std::printf("%-8s %-22s %12s %-5s\n", "key", "parameter", "value", "unit");
  for (std::size_t i = 0; i < metas.size(); ++i)
    std::printf("%-8s %-22s %12s %-5s\n", metas[i].key.c_str(), metas[i].label.c_str(),
                formatFixed(metas[i].unit.toDisplay(c.params[i]), metas[i].decimals + 2).c_str(),
                metas[i].unit.symbol.c_str());
  std::printf("\nPeak torque %.3f N m at PATA %.2f deg\n", metrics.peak.torque_Nm,
              radToDeg(metrics.peak.angle_rad));
  if (metrics.critical_rad)
    std::printf("Critical angle theta_c %.2f deg\n", radToDeg(*metrics.critical_rad));
  for (const auto& z : metrics.zones)
    std::printf("  %-9s %7.2f - %7.2f deg\n", z.kind.c_str(), radToDeg(z.from_rad),
                radToDeg(z.to_rad));
  std::printf(
      "Largest stored energy %.3f J\n\nSensitivities (per display unit of the parameter):\n",
      metrics.max_energy_J);
  std::printf("%-8s %16s %16s\n", "key", "dpeak (N m/u)", "dPATA (deg/u)");
  const auto& sens = o.sens;
  for (std::size_t i = 0; i < sens.size(); ++i) {
    const double scale = metas[i].unit.scale;
    std::printf(
        "%-8s %16s %16s  (u = %s)\n", sens[i].key.c_str(),
        sens[i].dpeak_Nm ? formatNumber(*sens[i].dpeak_Nm / scale, 5).c_str() : "-",
        sens[i].dpata_rad ? formatNumber(radToDeg(*sens[i].dpata_rad) / scale, 5).c_str() : "-",
        metas[i].unit.symbol.empty() ? "1" : metas[i].unit.symbol.c_str());
  }
}

// The curve every 15 deg (and at its last angle), with a wearer the load and the assist.
void printCurveTable(const CurveOutcome& o) {
  const bool wearer = o.wearer.has_value();
  std::printf("\n%10s %11s %9s", "angle_deg", "torque_Nm", "energy_J");
  if (wearer) std::printf(" %9s %9s", "load_Nm", "assist_%");
  std::printf("\n");
  for (std::size_t i = 0; i < o.grid.size(); ++i) {
    if (!(std::fmod(o.grid_deg[i] + 1e-9, 15.0) < 1e-6 || i + 1 == o.grid.size())) continue;
    std::printf("%10.1f %11.3f %9.3f", o.grid_deg[i], o.curve.torque_Nm[i], o.curve.energy_J[i]);
    if (wearer) {
      std::printf(" %9.3f %9s", o.load_curve[i],
                  o.fraction[i] ? formatFixed(100.0 * *o.fraction[i], 1).c_str() : "-");
    }
    std::printf("\n");
  }
}

}  // namespace

nlohmann::json curveJson(const CurveFlags& f, const CurveOutcome& o) {
  const Configured& c = o.c;
  nlohmann::json j;
  j["command"] = "curve";
  j["inputs"] = presetInputsJson(f.preset, c);
  j["inputs"]["step_deg"] = f.step_deg;
  j["inputs"]["wearer"] = o.wearer ? wearerInputsJson(o.wearer->spec) : nlohmann::json(nullptr);
  j["inputs"]["elbow_deg"] = f.arm.elbow_deg;
  j["inputs"]["tool_kg"] = f.arm.tool_kg;
  j["inputs"]["task_deg"] = f.task_deg;
  j["mechanism"] = {{"id", c.mech->id()},
                    {"title", c.mech->title()},
                    {"energy_consistent", c.mech->isEnergyConsistent()}};
  j["preset"] = {{"name", c.preset.name},
                 {"title", c.preset.title},
                 {"description", c.preset.description},
                 {"source", c.preset.source}};
  j["params"] = paramsJson(*c.mech, c.params);
  j["metrics"] = curveMetricsJson(o.metrics);
  j["sensitivities"] = curveSensitivitiesJson(o);
  j["curve"] = {{"angle_deg", toJsonArray(o.grid_deg)},
                {"torque_Nm", toJsonArray(o.curve.torque_Nm)},
                {"energy_J", toJsonArray(o.curve.energy_J)}};
  if (o.wearer) addCurveWearerJson(j, o);
  j["warnings"] = c.preset.warnings;
  return j;
}

void printCurveText(const CurveOutcome& o) {
  printCurveMetrics(o);
  printCurveTable(o);
  for (const auto& w : o.c.preset.warnings) std::cout << "warning: " << w << '\n';
}

}  // namespace exo::cli
