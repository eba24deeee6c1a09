exo_add_gtest(test_rom
  SOURCES test_kinematics.cpp test_coupling.cpp test_rom_map.cpp test_design_sweep.cpp
          test_torque_limits.cpp test_reference.cpp
  LIBS exo::rom)
