exo_core_area(anthropometry LIBS exo::common)
