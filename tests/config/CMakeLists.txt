exo_add_gtest(test_project_file SOURCES test_project_file.cpp LIBS exo::config)
