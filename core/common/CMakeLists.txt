exo_core_area(common LIBS nlohmann_json::nlohmann_json)
# Version of the whole studio, generated from the project() call.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/exo/common/version.hpp @ONLY)
target_include_directories(exo_common PUBLIC ${PROJECT_BINARY_DIR}/generated)
