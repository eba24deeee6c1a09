exo_add_qtest(test_studio SOURCES test_main_window.cpp LIBS exo_studio)
exo_add_qtest(test_measure_view SOURCES test_measure_view.cpp LIBS exo_studio exo::imaging)
exo_add_qtest(test_controller_view SOURCES test_controller_view.cpp LIBS exo_studio)
if(TARGET exostudio-device-check)
  target_compile_definitions(test_controller_view PRIVATE
                             EXOSTUDIO_DEVICE_CHECK="$<TARGET_FILE:exostudio-device-check>")
  add_dependencies(test_controller_view exostudio-device-check)
endif()
