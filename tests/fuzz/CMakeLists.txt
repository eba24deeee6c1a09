# libFuzzer targets (clang only). Built when EXOSTUDIO_FUZZ is on; tools/fuzz-config.sh configures
# a separate build directory with clang++-14, instruments every library with
# -fsanitize=fuzzer-no-link,address,undefined, builds fuzz_config_reader and runs it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EXOSTUDIO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
add_executable(fuzz_config_reader fuzz_config_reader.cpp)
target_link_libraries(fuzz_config_reader PRIVATE exo::config)
target_compile_options(fuzz_config_reader PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_config_reader PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
