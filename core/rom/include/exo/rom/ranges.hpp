#pragma once
// The ROM's extreme angles, found on the continuous model (not the map grid): the sagittal
// flexion and extension limits in the sagittal plane (theta_h = 0) and the horizontal F/E
// limits with the arm horizontal (theta_s = 90 deg), each walked out from the arm forward and
// horizontal in 0.25 deg steps and refined by bisection to 1e-12 rad. Angles in rad.

#include "exo/rom/coupling.hpp"

namespace exo::rom {

/// One end of a range: the last free angle and what stops the arm beyond it.
struct RangeEnd {
  double angle_rad = 0.0;
  RomCell limited_by = RomCell::Free;  ///< Free when the scan's end was reached unblocked
};

struct RomRanges {
  bool valid = false;       ///< the arm forward and horizontal is free (otherwise all ends are 0)
  RangeEnd sagittal_max;    ///< highest elevation in the sagittal plane (may pass pi: backwards);
                            ///< scanned up to 270 deg
  RangeEnd sagittal_min;    ///< lowest elevation; negative = extension; scanned down to -90 deg
  RangeEnd horizontal_max;  ///< outward theta_h with theta_s = 90 deg; scanned up to 180 deg
  RangeEnd horizontal_min;  ///< inward (negative) theta_h with theta_s = 90 deg; down to -180 deg
  double horizontalRange() const { return horizontal_max.angle_rad - horizontal_min.angle_rad; }
  double sagittalRange() const { return sagittal_max.angle_rad - sagittal_min.angle_rad; }
};

/// The ranges for one design. Validates design and limits (InputError).
RomRanges calcRomRanges(const RomDesign& design, const ExoJointLimits& limits);

}  // namespace exo::rom
