exo_add_gtest(test_project SOURCES test_results.cpp LIBS exo::project)
