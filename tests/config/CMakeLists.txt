# Tests of core/config. test_device_check runs the real exostudio-device-check when it is built.
# The export path from the project's inputs (core/project's device_export) is tested here with the
# files it writes (fixtures.hpp); the project file itself is tests/project's.
set(config_tests fixtures.cpp test_canonical.cpp test_crypto.cpp test_level_table.cpp test_schema.cpp
    test_validate.cpp test_config_file.cpp test_diff.cpp test_atomic_export.cpp test_passive_sheet.cpp
    test_device_export.cpp test_version.cpp test_cross_field.cpp test_tool_target.cpp
    test_target_parts.cpp test_export_device.cpp)
if(TARGET exostudio-device-check)
  list(APPEND config_tests test_device_check.cpp)
endif()
exo_add_gtest(test_config UNITY SOURCES ${config_tests} LIBS exo::config exo::project)
if(TARGET exostudio-device-check)
  target_compile_definitions(test_config PRIVATE EXOSTUDIO_DEVICE_CHECK="$<TARGET_FILE:exostudio-device-check>")
  add_dependencies(test_config exostudio-device-check)
endif()

# Independent check of the committed schema with Python's jsonschema, when it is installed.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema" RESULT_VARIABLE no_jsonschema
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_jsonschema EQUAL 0)
    file(GLOB signed_samples ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/fuzz_config_reader/*_signed.json)
    add_test(NAME ConfigSchema.ValidatesWithPythonJsonschema
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                     ${PROJECT_SOURCE_DIR}/assets/schema/device-config.schema.json ${signed_samples})
    set_tests_properties(ConfigSchema.ValidatesWithPythonJsonschema PROPERTIES LABELS core)
  endif()
endif()
