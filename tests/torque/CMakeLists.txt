exo_add_gtest(test_torque_pulley
  SOURCES test_pulley_geometry.cpp test_pulley.cpp test_pulley_sensitivity.cpp
          test_motorised.cpp test_pulley_beta.cpp test_mechanism_svg.cpp
  LIBS exo::torque)
