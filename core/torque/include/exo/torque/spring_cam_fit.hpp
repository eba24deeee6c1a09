#pragma once
// Fitting the spring-cam geometry to the curve Ding et al. 2023 publish (seed 000, figure 3(f)
// and its text; SPEC 4.1). The paper gives k = 13.5 N/mm and r0 = 25 mm but not the cam
// geometry; these are the facts its text states, which the fit reproduces with k and r0 fixed.

#include <string>
#include <vector>

#include "exo/torque/least_squares.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// The published behaviour, each with the tolerance that scales its residual (one tolerance =
/// residual 1). Tolerances reflect how precisely the text states each fact ("about").
struct PublishedSpringCamCurve {
  double torque_at_0_Nm = 1.0;   ///< "small assistive torque (about 1 Nm) near 0 deg"
  double peak_Nm = 10.0;         ///< "maximum assistive torque is approximately 10 Nm"
  double pata_deg = 105.0;       ///< SPEC 4.1: peak near 105 deg (text: 90-120 deg)
  double zero_from_deg = 145.0;  ///< "not compressed (from 145 deg to 180 deg)"
  double torque_tol_Nm = 0.5;
  double angle_tol_deg = 5.0;
};

struct SpringCamFitResult {
  ParamValues params;
  LsqStatus status = LsqStatus::Stalled;
  int iterations = 0;
  double rms_residual = 0.0;    ///< RMS of the four scaled residuals (1 = one tolerance)
  double torque_at_0_Nm = 0.0;  ///< achieved values
  double peak_Nm = 0.0;
  double pata_deg = 0.0;
  double zero_from_deg = 0.0;
};

/// Bounds of the geometry search (SI), "sensible" for a back-mounted generator: cam radius
/// 10-40 mm, eccentricity 2-25 mm, roller radius 3-8 mm, roller offsets 10-80 mm, cavity 0-60 mm,
/// and the hinge start angle alpha_0 130-200 deg (docs/decisions.md D-TORQUE-3).
struct CamSearchBounds {
  std::vector<std::string> keys{"r", "dr", "r3", "h", "w", "l0", "alpha_0"};
  std::vector<double> lo{0.010, 0.002, 0.003, 0.010, 0.010, 0.0, 2.2689280275926285};
  std::vector<double> hi{0.040, 0.025, 0.008, 0.080, 0.080, 0.060, 3.490658503988659};
};

/// Fits the parameters named in `bounds` (default r, dr, r3, h, w, l0, alpha_0) of the
/// "spring_cam" mechanism from `start` by Levenberg-Marquardt; k and r0 are kept as given.
/// Throws InputError when `start` is invalid.
SpringCamFitResult fitSpringCamToPublished(const ParamValues& start,
                                           const PublishedSpringCamCurve& target = {},
                                           const CamSearchBounds& bounds = {});

/// Global search: `samples` random geometries within `bounds` (std::mt19937 seeded with `seed`,
/// uniform per parameter), the `starts` best valid ones refined by fitSpringCamToPublished; the
/// best result. The shipped preset came from samples 6000, starts 24, seed 2023
/// (docs/decisions.md D-TORQUE-3).
SpringCamFitResult searchSpringCamGeometry(const ParamValues& base, int samples, int starts,
                                           unsigned seed,
                                           const PublishedSpringCamCurve& target = {},
                                           const CamSearchBounds& bounds = {});

/// The achieved features of a parameter set, as in SpringCamFitResult (InputError if invalid).
SpringCamFitResult evaluateSpringCamFeatures(const ParamValues& p,
                                             const PublishedSpringCamCurve& target = {});

}  // namespace exo::torque
