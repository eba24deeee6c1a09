exo_add_qtest(test_studio SOURCES test_main_window.cpp LIBS exo_studio)
