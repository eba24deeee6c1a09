#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "exo/common/units.hpp"
#include "exo/control/preview.hpp"
#include "exo/control/simple_assist_model.hpp"

using namespace exo;
using namespace exo::control;

TEST(PreviewSmoke, Levels) {
  const auto model = makeDefaultAssistModel();
  for (std::string name : {"levels", "paper"}) {
    const Script sc = makeScript(name);
    PreviewInputs in;
    in.wearer = makeWearer({1.75, 70.0});
    in.mechanism = model.get();
    in.arm = sc.arm;
    in.switches = sc.switches;
    in.initial_mode = sc.initial_mode;
    in.duration_s = sc.duration_s;
    auto t0 = std::chrono::steady_clock::now();
    const PreviewResult r = runPreview(in);
    auto t1 = std::chrono::steady_clock::now();
    std::cout << name << " took " << std::chrono::duration<double>(t1 - t0).count() << " s\n";
    std::cout << r.stability.summary << "\n";
    for (const auto& l : r.log) std::cout << "  " << l << "\n";
    for (const auto& w : r.warnings) std::cout << "  W " << w << "\n";
    for (const auto& tr : r.transitions)
      std::cout << "  " << tr.kind << " " << tr.from_mode << "->" << tr.to_mode << " start " << tr.start_s
                << " " << tr.from_m * 1e3 << "->" << tr.to_m * 1e3 << " mm profile " << tr.profile_s
                << " " << tr.ended << " dur " << tr.duration_s << " E " << tr.energy_J << " P "
                << tr.mean_power_W << " ipk " << tr.peak_current_A << " settled " << tr.settled_travel_m * 1e3 << "\n";
    const auto& e = r.energy;
    std::cout << "bat " << e.battery_J << " el " << e.electrical_J << " cu " << e.copper_J << " mf "
              << e.motor_friction_J << " tf " << e.transmission_J << " drv " << e.driver_J << " wire "
              << e.wire_work_J << " resid " << r.balance_residual_J << " life " << r.battery_life_h
              << " ipk " << r.peak_current_A << " fail " << r.loop_failure.reason << "\n";
    const auto c = comparePaper(in, r);
    std::cout << "steps " << c.level_steps << " mean " << c.mean_step_m * 1e3 << " err " << c.max_step_error_m * 1e3
              << " t " << c.mean_step_time_s << " E " << c.mean_step_energy_J << " P " << c.mean_step_power_W
              << " life " << c.paper_style_life_h << "\n";
  }
}
