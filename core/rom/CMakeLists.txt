exo_core_area(rom LIBS exo::common Eigen3::Eigen)
