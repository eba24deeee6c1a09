// The CSV, JSON and text of `exostudio-cli rom` (rom_output.hpp).

#include "rom_output.hpp"

#include <cmath>
#include <cstdio>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/reference.hpp"

namespace exo::cli {
namespace {

using namespace exo::rom;

double roundRomDeg(double rad) {
  return std::round(radToDeg(rad) * 1e6) / 1e6;
}

// JSON key of a metadata entry in display units: "phi_rad" -> "phi_deg", "dv_m" -> "dv_mm".
std::string displayKey(const ParamMeta& m) {
  const std::string base = m.key.substr(0, m.key.rfind('_'));
  return base + "_" + m.unit.symbol;
}

std::string describeRomCell(RomCell c) {
  switch (c) {
    case RomCell::Free:
      return "end of the scan";
    case RomCell::ExoHorizontalLimit:
      return "exoskeleton's horizontal stop";
    case RomCell::ExoSagittalLimit:
      return "exoskeleton's sagittal stop";
    case RomCell::ArmHitsJoint:
      return "arm meets the horizontal joint";
  }
  return "";
}

CsvTable romMapTable(const RomMap& map) {
  CsvTable t{
      {"theta_h_deg", "theta_s_deg", "free", "cell_code", "exo_h_deg", "exo_s_deg", "slip_mm"},
      std::vector<std::vector<double>>(7)};
  for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih)
    for (std::size_t is = 0; is < map.s_rad.size(); ++is) {
      const std::size_t c = ih * map.s_rad.size() + is;
      t.columns[0].push_back(roundRomDeg(map.h_rad[ih]));
      t.columns[1].push_back(roundRomDeg(map.s_rad[is]));
      t.columns[2].push_back(map.cells[c] == RomCell::Free ? 1.0 : 0.0);
      t.columns[3].push_back(static_cast<double>(map.cells[c]));
      t.columns[4].push_back(radToDeg(map.exo_h_rad[c]));
      t.columns[5].push_back(radToDeg(map.exo_s_rad[c]));
      t.columns[6].push_back(map.slip_m[c] * 1e3);
    }
  return t;
}

nlohmann::json romInputsJson(const RomFlags& f) {
  nlohmann::json in;
  const auto& dm = romDesignParams();
  for (std::size_t i = 0; i < dm.size(); ++i) in[displayKey(dm[i])] = f.design_display[i];
  const auto& lm = exoJointLimitParams();
  for (std::size_t i = 0; i < lm.size(); ++i) in[displayKey(lm[i])] = f.limits_display[i];
  in["step_deg"] = f.step_deg;
  in["torque_csv"] = f.torque_csv.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.torque_csv);
  in["zero_tol_Nm"] = f.zero_tol_Nm;
  in["csv_map"] = f.csv_map;
  return in;
}

nlohmann::json romSimulatedJson(const RomOutcome& o) {
  const RomRanges& r = o.ranges;
  auto end = [](const RangeEnd& e) {
    return nlohmann::json{{"angle_deg", radToDeg(e.angle_rad)},
                          {"limited_by", toString(e.limited_by)}};
  };
  return {{"valid", r.valid},
          {"sagittal_max", end(r.sagittal_max)},
          {"sagittal_min", end(r.sagittal_min)},
          {"horizontal_max", end(r.horizontal_max)},
          {"horizontal_min", end(r.horizontal_min)},
          {"horizontal_range_deg", radToDeg(r.horizontalRange())},
          {"free_fraction", o.map.free_fraction},
          {"max_abs_slip_mm", o.map.max_abs_slip_free_m * 1e3}};
}

nlohmann::json romComparisonJson(const RomOutcome& o) {
  const MeasuredRomTable& hit = measuredRomHitPose();
  auto cmp = [](const MeasuredRom& m, double sim, bool covers) {
    return nlohmann::json{{"key", m.key},
                          {"simulated_deg", radToDeg(sim)},
                          {"measured_with_device_deg", radToDeg(m.with_rad)},
                          {"measured_with_device_sd_deg", radToDeg(m.with_sd_rad)},
                          {"measured_without_device_deg", radToDeg(m.without_rad)},
                          {"measured_without_device_sd_deg", radToDeg(m.without_sd_rad)},
                          {"covers", covers}};
  };
  return {cmp(hit.rows[0], o.ranges.sagittal_max.angle_rad, o.covers_sagittal),
          cmp(hit.rows[1], o.ranges.horizontalRange(), o.covers_horizontal)};
}

nlohmann::json romZonesJson(const RomFlags& f, const RomOutcome& o) {
  if (f.torque_csv.empty()) return nullptr;
  nlohmann::json zones = nlohmann::json::array();
  for (const auto& z : o.zones)
    zones.push_back({{"exo_from_deg", radToDeg(z.exo_from_rad)},
                     {"exo_to_deg", radToDeg(z.exo_to_rad)},
                     {"wearer_from_deg", radToDeg(z.wearer_from_rad)},
                     {"wearer_to_deg", radToDeg(z.wearer_to_rad)}});
  return zones;
}

nlohmann::json romMeasuredJson() {
  nlohmann::json measured = nlohmann::json::array();
  for (const MeasuredRomTable* t : measuredRomTables()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& m : t->rows)
      rows.push_back({{"key", m.key},
                      {"label", m.label},
                      {"without_deg", radToDeg(m.without_rad)},
                      {"without_sd_deg", radToDeg(m.without_sd_rad)},
                      {"with_deg", radToDeg(m.with_rad)},
                      {"with_sd_deg", radToDeg(m.with_sd_rad)}});
    measured.push_back({{"id", t->id},
                        {"device", t->device},
                        {"source", t->source},
                        {"method", t->method},
                        {"rows", rows}});
  }
  return measured;
}

nlohmann::json romGridJson(const RomFlags& f, const RomGrid& grid) {
  return {{"theta_h_min_deg", radToDeg(grid.h_min_rad)},
          {"theta_h_max_deg", radToDeg(grid.h_max_rad)},
          {"theta_s_min_deg", radToDeg(grid.s_min_rad)},
          {"theta_s_max_deg", radToDeg(grid.s_max_rad)},
          {"step_deg", f.step_deg},
          {"count_h", grid.countH()},
          {"count_s", grid.countS()}};
}

nlohmann::json romEnvelopeJson(const RomMap& map) {
  nlohmann::json env_h = nlohmann::json::array(), env_s = nlohmann::json::array();
  for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih) {
    env_h.push_back(roundRomDeg(map.h_rad[ih]));
    env_s.push_back(map.envelope_valid[ih] ? nlohmann::json(roundRomDeg(map.envelope_s_rad[ih]))
                                           : nlohmann::json(nullptr));
  }
  return {{"theta_h_deg", env_h}, {"theta_s_max_deg", env_s}};
}

// The design, the simulated ROM beside the measured one at the hit pose, the ends.
void printRomRanges(const RomFlags& f, const RomOutcome& o) {
  const RomRanges& r = o.ranges;
  const MeasuredRomTable& hit = measuredRomHitPose();
  const MeasuredRom& m_sag = hit.rows[0];
  const MeasuredRom& m_hor = hit.rows[1];
  std::printf(
      "ROM check (seed 001 kinematics): phi %s deg, d_v %s mm, d_b %s mm, D_user %s mm, "
      "D_exo %s mm, arm clearance %s mm\n",
      formatNumber(f.design_display[0]).c_str(), formatNumber(f.design_display[1]).c_str(),
      formatNumber(f.design_display[2]).c_str(), formatNumber(f.design_display[3]).c_str(),
      formatNumber(f.design_display[4]).c_str(), formatNumber(f.design_display[5]).c_str());
  std::printf("Exoskeleton stops: horizontal %s..%s deg, sagittal %s..%s deg\n\n",
              formatNumber(f.limits_display[0]).c_str(), formatNumber(f.limits_display[1]).c_str(),
              formatNumber(f.limits_display[2]).c_str(), formatNumber(f.limits_display[3]).c_str());
  if (!r.valid) {
    std::printf("The arm forward and horizontal (theta_h 0, theta_s 90 deg) collides: no ROM.\n");
  }
  std::printf("%-26s %10s   %-36s %s\n", "", "simulated", "measured with / without device",
              "covers");
  std::printf("%-26s %6.1f deg   %6.2f +- %.2f / %6.2f +- %.2f deg %6s\n",
              "Sagittal flexion maximum", radToDeg(r.sagittal_max.angle_rad),
              radToDeg(m_sag.with_rad), radToDeg(m_sag.with_sd_rad), radToDeg(m_sag.without_rad),
              radToDeg(m_sag.without_sd_rad), o.covers_sagittal ? "yes" : "no");
  std::printf("%-26s %6.1f deg   %6.2f +- %.2f / %6.2f +- %.2f deg %6s\n", "Horizontal F/E span",
              radToDeg(r.horizontalRange()), radToDeg(m_hor.with_rad), radToDeg(m_hor.with_sd_rad),
              radToDeg(m_hor.without_rad), radToDeg(m_hor.without_sd_rad),
              o.covers_horizontal ? "yes" : "no");
  std::printf("(measured: %s)\n\n", hit.source.c_str());
  std::printf(
      "Sagittal: flexion to %.1f deg (%s), extension to %.1f deg (%s)\n",
      radToDeg(r.sagittal_max.angle_rad), describeRomCell(r.sagittal_max.limited_by).c_str(),
      -radToDeg(r.sagittal_min.angle_rad), describeRomCell(r.sagittal_min.limited_by).c_str());
  std::printf(
      "Horizontal (arm at 90 deg): %.1f deg inward (%s) to %.1f deg outward (%s)\n",
      -radToDeg(r.horizontal_min.angle_rad), describeRomCell(r.horizontal_min.limited_by).c_str(),
      radToDeg(r.horizontal_max.angle_rad), describeRomCell(r.horizontal_max.limited_by).c_str());
}

// The map, the safety limit, the zero-torque zones, the envelope and seed 000's measured ROM.
void printRomMap(const RomFlags& f, const RomOutcome& o) {
  const RomMap& map = o.map;
  const SafetyCheck& safety = o.safety;
  std::printf("Map %d x %d at %s deg: %.1f %% of poses free; largest sleeve slip %.1f mm\n",
              o.grid.countH(), o.grid.countS(), formatNumber(f.step_deg).c_str(),
              100.0 * map.free_fraction, map.max_abs_slip_free_m * 1e3);
  std::printf(
      "Safety limit: exoskeleton %.0f deg = wearer %.1f deg; %s\n", radToDeg(safety.exo_limit_rad),
      radToDeg(safety.wearer_limit_rad),
      safety.limits_rom ? "it cuts the simulated ROM" : "it does not cut the simulated ROM");
  if (!f.torque_csv.empty()) {
    if (o.zones.empty()) std::printf("Zero torque: nowhere on the curve\n");
    for (const auto& z : o.zones)
      std::printf("Zero torque: exoskeleton %.1f..%.1f deg = wearer %.1f..%.1f deg\n",
                  radToDeg(z.exo_from_rad), radToDeg(z.exo_to_rad), radToDeg(z.wearer_from_rad),
                  radToDeg(z.wearer_to_rad));
  }
  std::printf("\nEnvelope max theta_s,user (deg) by theta_h,user (deg):\n");
  for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih) {
    const double h = roundRomDeg(map.h_rad[ih]);
    if (std::fmod(std::abs(h) + 1e-9, 15.0) > 1e-6 && ih + 1 != map.h_rad.size()) continue;
    if (map.envelope_valid[ih])
      std::printf("  %7.1f  %6.1f\n", h, radToDeg(map.envelope_s_rad[ih]));
    else
      std::printf("  %7.1f  none\n", h);
  }
  const MeasuredRomTable& bc = measuredRomBowdenCable();
  std::printf("\nMeasured ROM, %s\n(%s), without / with device:\n", bc.device.c_str(),
              bc.source.c_str());
  for (const auto& m : bc.rows)
    std::printf("  %-18s %6.2f +- %.2f / %6.2f +- %.2f deg\n", m.label.c_str(),
                radToDeg(m.without_rad), radToDeg(m.without_sd_rad), radToDeg(m.with_rad),
                radToDeg(m.with_sd_rad));
}

}  // namespace

CsvTable romCsvTable(const RomFlags& f, const RomMap& map) {
  return f.csv_map ? romMapTable(map) : makeRomEnvelopeTable(map);
}

nlohmann::json romJson(const RomFlags& f, const RomOutcome& o) {
  nlohmann::json j;
  j["command"] = "rom";
  j["inputs"] = romInputsJson(f);
  j["simulated"] = romSimulatedJson(o);
  j["comparison"] = romComparisonJson(o);
  j["safety"] = {{"exo_limit_deg", radToDeg(o.safety.exo_limit_rad)},
                 {"wearer_limit_deg", radToDeg(o.safety.wearer_limit_rad)},
                 {"sagittal_max_within_deg", radToDeg(o.safety.sagittal_max_within_rad)},
                 {"limits_rom", o.safety.limits_rom}};
  j["zero_torque_zones"] = romZonesJson(f, o);
  j["measured"] = romMeasuredJson();
  j["grid"] = romGridJson(f, o.grid);
  j["envelope"] = romEnvelopeJson(o.map);
  return j;
}

void printRomText(const RomFlags& f, const RomOutcome& o) {
  printRomRanges(f, o);
  printRomMap(f, o);
}

}  // namespace exo::cli
