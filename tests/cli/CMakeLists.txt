# CLI tests run the real exostudio-cli binary (cli_runner.hpp); one test_*.cpp per command.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
exo_add_gtest(test_cli SOURCES ${cli_tests} cli_runner.cpp LIBS exo::common nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE EXOSTUDIO_CLI="$<TARGET_FILE:exostudio-cli>")
add_dependencies(test_cli exostudio-cli)
