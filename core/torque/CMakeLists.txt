exo_core_area(torque LIBS exo::anthropometry exo::common Eigen3::Eigen PRIVATE_LIBS nlohmann_json::nlohmann_json)
