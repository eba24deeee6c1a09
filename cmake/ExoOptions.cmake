# Build options of Exo Studio. All carry the EXOSTUDIO_ prefix.
option(EXOSTUDIO_BUILD_GUI   "Build the Qt studio and its widgets" ON)
option(EXOSTUDIO_BUILD_APPS  "Build the command-line programs and the installer" ON)
option(EXOSTUDIO_BUILD_TESTS "Build the test suite" ON)
option(EXOSTUDIO_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
option(EXOSTUDIO_WERROR      "Treat compiler warnings as errors (CI sets this)" OFF)
option(EXOSTUDIO_FUZZ        "Build the libFuzzer targets in tests/fuzz (clang only; tools/fuzz.sh)" OFF)
set(EXOSTUDIO_SANITIZE OFF CACHE STRING "OFF, ON or address (ASan + UBSan), thread (TSan)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Source tree assets (presets, schema) for tests and for running from the build tree.
set(EXOSTUDIO_ASSET_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)
# Uninitialised Eigen matrices read as NaN in debug builds, so a missed initialisation shows.
add_compile_definitions($<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)
