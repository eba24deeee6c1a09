# The studio's document, Qt-free: the project (its file, salvaging reader, diff and parts), what
# the studio shows about it, derived part by part (load, curve and metrics, sensitivities, range
# of motion, torque-side limits), and the export path from a project to its device file
# (device_export, projectFromDevice). The studio's document, the CLI and the benchmarks use it;
# it depends on config (the device file), control (the controller's gains), torque, rom and
# anthropometry.
exo_core_area(project LIBS exo::config exo::control exo::torque exo::rom exo::anthropometry
              exo::common PRIVATE_LIBS nlohmann_json::nlohmann_json)
