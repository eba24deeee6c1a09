# exo_add_gtest(name [UNITY] SOURCES a.cpp b.cpp LIBS exo::x): a GoogleTest binary whose cases
# CTest lists one by one, labelled "core" so the sanitizer run can select them. UNITY compiles
# the sources in batches of 5 (GoogleTest and nlohmann/json are parsed and instantiated once
# per batch, not once per file: docs/decisions.md D-CI-3); their file-local names must differ.
include(GoogleTest)
function(exo_add_gtest name)
  cmake_parse_arguments(ARG "UNITY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
    # An included file's fixture in an anonymous namespace is what GCC warns of in a header;
    # in a batch each test file is included.
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} exo::test_support GTest::gtest GTest::gtest_main)
  exo_use_gtest_pch(${name})
  target_compile_definitions(${name} PRIVATE EXOSTUDIO_ASSET_DIR="${EXOSTUDIO_ASSET_DIR}")
  exo_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)
endfunction()

# exo_add_qtest(name SOURCES a.cpp LIBS exo::widgets): a QtTest binary run under the offscreen
# platform (see tests/qt_test_main.hpp), labelled "gui".
function(exo_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
  exo_set_warnings(${name})
  exo_reuse_qt_test_pch(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()
