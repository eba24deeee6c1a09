exo_add_qtest(test_studio SOURCES test_main_window.cpp LIBS exo_studio)
exo_add_qtest(test_measure_view SOURCES test_measure_view.cpp LIBS exo_studio exo::imaging)
