file(GLOB torque_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
exo_add_gtest(test_torque SOURCES ${torque_tests} LIBS exo::torque)
