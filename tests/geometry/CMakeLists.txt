file(GLOB geometry_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
exo_add_gtest(test_geometry SOURCES ${geometry_tests} LIBS exo::geometry)
