#pragma once
// Bench measurements: a measured torque curve (CSV "angle_deg,torque_Nm", header required, as
// from a test bench) compared against a model and fitted (docs/decisions.md D-TORQUE-10).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exo/torque/inverse.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

struct MeasuredCurve {
  std::vector<double> theta_rad;
  std::vector<double> torque_Nm;
  std::vector<std::string> warnings;  ///< "<origin>: line 9: ..." (a row cut short, say)
};

/// Parses CSV text with columns angle_deg (0-180) and torque_Nm (other columns ignored).
/// InputError listing the line-numbered problems (never a crash); what may be a file cut short
/// is read with a warning in MeasuredCurve::warnings (csv_read.hpp).
MeasuredCurve parseMeasuredCurve(std::string_view text, const std::string& origin);
MeasuredCurve readMeasuredCurve(const std::string& path);

struct MeasuredComparison {
  std::size_t points = 0;
  double rms_Nm = 0.0;      ///< RMS of model - measured over the points
  double max_abs_Nm = 0.0;  ///< largest |model - measured|
  double max_at_rad = 0.0;  ///< where it occurs
  double pata_rad = 0.0;    ///< the model's PATA
  double model_peak_Nm = 0.0;
  /// Measured torque at the model's PATA (linear interpolation between the nearest measured
  /// angles on either side; empty when the PATA lies outside the measured range) and the error
  /// model - measured there.
  std::optional<double> measured_at_pata_Nm;
  std::optional<double> error_at_pata_Nm;
};

/// InputError when `p` is invalid.
MeasuredComparison compareToMeasured(const Mechanism& mech, const ParamValues& p,
                                     const MeasuredCurve& measured);

/// fitParams to the measured points.
FitResult fitToMeasured(const Mechanism& mech, const ParamValues& start,
                        const std::vector<std::string>& keys, const MeasuredCurve& measured,
                        const FitOptions& options = {});

}  // namespace exo::torque
