# exo_add_gtest(name SOURCES a.cpp b.cpp LIBS exo::x): a GoogleTest binary whose cases CTest
# lists one by one, labelled "core" so the sanitizer run can select them.
include(GoogleTest)
function(exo_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE EXOSTUDIO_ASSET_DIR="${EXOSTUDIO_ASSET_DIR}")
  exo_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)
endfunction()
