# Device configuration files: format, canonical JSON, signing, schema, validation, reader, diff.
# The level table comes from core/torque's motorised model (exo::torque); the studio's project file
# also keeps the ROM design (exo::rom).
# Qt-free; the device program (app/device-check) links only this library and its dependencies.
exo_core_area(config LIBS exo::torque exo::rom exo::control exo::anthropometry exo::common
              PRIVATE_LIBS nlohmann_json::nlohmann_json sodium)
# The public headers use nlohmann::json in a few signatures.
target_link_libraries(exo_config PUBLIC nlohmann_json::nlohmann_json)
