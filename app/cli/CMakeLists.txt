# exostudio-cli: every subcommand is one cmd_*.cpp file that registers itself (command.hpp).
file(GLOB cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(exostudio-cli main.cpp number_flags.cpp output.cpp part_flags.cpp plot_flags.cpp torque_view_plot.cpp wearer_flags.cpp ${cmd_sources})
get_property(core_libs GLOBAL PROPERTY EXO_CORE_LIBS)
target_link_libraries(exostudio-cli PRIVATE ${core_libs} exo::widgets CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(exostudio-cli PRIVATE EXOSTUDIO_ASSET_DIR="${EXOSTUDIO_ASSET_DIR}")
exo_set_warnings(exostudio-cli)
install(TARGETS exostudio-cli RUNTIME DESTINATION bin)
