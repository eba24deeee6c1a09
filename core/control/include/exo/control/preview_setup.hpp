#pragma once
// The preview's default scenario, shared by `exostudio-cli preview` and the studio's controller
// view so both run the same thing when nothing else is asked for.

#include "exo/control/arm_script.hpp"
#include "exo/control/preview.hpp"

namespace exo::control {

/// The built-in script the preview runs when none is named: seed 002's operating sequence
/// (free mode, -1 with the arm raised and held so the PATA is captured, levels 1 -> 2 -> 3 -> 1,
/// -1 to reset, 0 = free mode; arm_script.hpp).
inline constexpr const char* kDefaultScript = "paper";

/// Puts `script`'s arm trajectory, switch presses, initial mode and duration (s) into `in`;
/// the other inputs (wearer, drive, loop, modes, mechanism, output rate) are left as they are.
void applyScript(const Script& script, PreviewInputs& in);

}  // namespace exo::control
