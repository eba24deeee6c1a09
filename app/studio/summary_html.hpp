#pragma once
// The numbers under the torque view's plot: the arm load, the segments and the assist, as rich
// text in three columns (two in a narrow window).

#include <QString>

#include "exo/project/results.hpp"

namespace exo::studio {

/// The summary of `load` and `mechanism`; `narrow`: the segments under the load, two columns.
/// The tones follow the theme at the time of the call.
QString summaryHtml(const project::LoadResult& load, const project::MechanismResult& mechanism,
                    bool narrow);

}  // namespace exo::studio
