# exostudio-device-check: stands for the device side. Links only the Qt-free reader (core/config)
# and what it needs; no CLI11, no Qt.
add_executable(exostudio-device-check main.cpp)
target_link_libraries(exostudio-device-check PRIVATE exo::config)
exo_set_warnings(exostudio-device-check)
install(TARGETS exostudio-device-check RUNTIME DESTINATION bin)
