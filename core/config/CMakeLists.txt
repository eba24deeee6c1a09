# Device configuration files: format, canonical JSON, signing, schema, validation, reader, diff.
# The level table comes from core/torque's motorised model (exo::torque). Only what a device file
# needs: the studio's project and the export path from it are core/project's (issue 21).
# Qt-free; the device program (app/device-check) links only this library and its dependencies.
exo_core_area(config LIBS exo::torque exo::anthropometry exo::common
              PRIVATE_LIBS nlohmann_json::nlohmann_json sodium)
# The public headers use nlohmann::json in a few signatures.
target_link_libraries(exo_config PUBLIC nlohmann_json::nlohmann_json)
