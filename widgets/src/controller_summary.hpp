#pragma once
// Private to widgets: the controller view's summary as rich text, the model's figures beside
// seed 002's published ones (control::seed002Figures), and the run's transitions.

#include <QString>

#include "exo/control/drive.hpp"
#include "exo/control/preview_policy.hpp"

namespace exo::widgets {

/// The summary of `o` (empty when nothing ran and no loop check was made); `drive`: the run's
/// motor and battery settings.
QString controllerSummaryHtml(const control::PreviewOutcome& o, const control::DriveParams& drive);

}  // namespace exo::widgets
