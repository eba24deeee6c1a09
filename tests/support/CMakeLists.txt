# Helpers every test binary may use: scratch directories that are cleaned up, and a runner for
# the real programs of this build (their JSON read with nlohmann). No Qt, no GoogleTest.
add_library(exo_test_support STATIC exo/testing/scratch_dir.cpp exo/testing/run_program.cpp
            exo/testing/box_stl.cpp)
add_library(exo::test_support ALIAS exo_test_support)
target_include_directories(exo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exo_test_support PUBLIC nlohmann_json::nlohmann_json)
exo_set_warnings(exo_test_support)

# The test-only fourth torque generator (issue 21): one folder and one registration, as a new
# generator is added; every page and command is run on it.
add_library(exo_test_generator STATIC exo/testing/test_generator/test_generator.cpp)
add_library(exo::test_generator ALIAS exo_test_generator)
target_include_directories(exo_test_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exo_test_generator PUBLIC exo::torque)
exo_set_warnings(exo_test_generator)
