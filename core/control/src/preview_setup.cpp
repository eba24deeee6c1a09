// The preview's default scenario (preview_setup.hpp).

#include "exo/control/preview_setup.hpp"

namespace exo::control {

void applyScript(const Script& script, PreviewInputs& in) {
  in.arm = script.arm;
  in.switches = script.switches;
  in.initial_mode = script.initial_mode;
  in.duration_s = script.duration_s;
}

}  // namespace exo::control
