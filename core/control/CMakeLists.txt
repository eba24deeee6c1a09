exo_core_area(control LIBS exo::anthropometry exo::common Eigen3::Eigen)
