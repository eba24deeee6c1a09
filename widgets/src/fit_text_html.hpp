#pragma once
// Internal: the fitting page's rich text, from core/fitting's words (describeSettings, the
// warnings, the summary), so the page and the report say the same thing.

#include <QString>
#include <vector>

#include "exo/fitting/fit.hpp"
#include "exo/fitting/fitter_units.hpp"

namespace exo::widgets {

QString settingsHtml(const fitting::DeviceFit& f);
QString assistHtml(const fitting::FitRequest& rq, const fitting::DeviceFit& f);
QString summaryHtml(const fitting::DeviceFit& f);
QString warningsHtml(const std::vector<fitting::FitWarning>& warnings);
/// The devices side by side: setting, assist at the task, per cent of the load, PATA, warnings.
QString compareHtml(const fitting::FitRequest& rq, const std::vector<fitting::DeviceFit>& fits);

}  // namespace exo::widgets
