#pragma once
// Parameter metadata: the single source of truth for every editable quantity (wearer and task
// inputs, mechanism parameters, the ROM design, the controller settings). Editors, range
// checks, CLI --set flags and help, project-file keys and the device schema's leaves read it
// (docs/decisions.md D-ONE-5 lists what is still bound by index).
// Values are stored in SI; a DisplayUnit converts to what a person reads (mm, deg, N/mm).

#include <string>
#include <vector>

namespace exo {

/// How an SI quantity is shown: display = si * scale, labelled `symbol`.
struct DisplayUnit {
  std::string si;      ///< SI unit name, e.g. "m", "rad", "N/m"
  std::string symbol;  ///< display unit, e.g. "mm", "deg", "N/mm"
  double scale = 1.0;  ///< display value per SI value
  double toDisplay(double value_si) const { return value_si * scale; }
  double fromDisplay(double value_display) const { return value_display / scale; }
};

namespace units {
DisplayUnit metre();          ///< m shown as m
DisplayUnit millimetre();     ///< m shown as mm
DisplayUnit degree();         ///< rad shown as deg
DisplayUnit kilogram();       ///< kg shown as kg
DisplayUnit newtonMetre();    ///< N m shown as N m
DisplayUnit newtonPerMm();    ///< N/m shown as N/mm
DisplayUnit newton();         ///< N shown as N
DisplayUnit dimensionless();  ///< ratio shown as is
DisplayUnit percent();        ///< ratio shown as %
DisplayUnit centimetre();     ///< m shown as cm (the fitting page)
DisplayUnit inch();           ///< m shown as in (the fitting page, imperial)
DisplayUnit pound();          ///< kg shown as lb (the fitting page, imperial)
}  // namespace units

/// Metadata of one scalar parameter. All numbers are SI; step is the editor's increment.
struct ParamMeta {
  std::string key;     ///< machine name used in files and CLI, e.g. "height_m"
  std::string label;   ///< human name, e.g. "Stature"
  std::string symbol;  ///< symbol used in the papers, e.g. "H"
  DisplayUnit unit;    ///< SI and display unit
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  double step = 0.0;
  int decimals = 2;         ///< display decimals
  std::string description;  ///< one line for tooltips and --help
};

/// The range as the metadata states it in display units. toDisplay(min_value) carries the
/// rounding of two conversions (60 deg is stored as 1.0471975511965976 rad and shown as
/// 59.999999999999993): these give the stated number, to 12 significant digits (D-ONE-9).
double displayMin(const ParamMeta& meta);
double displayMax(const ParamMeta& meta);

/// Throws InputError unless `value_si` is finite and within [min, max] as stated (a bound typed
/// in display units is accepted, whatever the rounding of its conversion to SI); the message
/// names the field, the value and the range in display units.
void checkParam(const ParamMeta& meta, double value_si);
/// As checkParam, the message naming the input as `label` (`field`): the device file's "Rail
/// angle" (beta_deg) is the rope's beta under another name.
void checkParam(const ParamMeta& meta, double value_si, const std::string& label,
                const std::string& field);

/// The metadata with `key`, or nullptr.
const ParamMeta* findParam(const std::vector<ParamMeta>& metas, const std::string& key);

}  // namespace exo
