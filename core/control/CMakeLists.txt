exo_core_area(control LIBS exo::torque exo::anthropometry exo::common Eigen3::Eigen)
