# The studio's document: its results, and the project file (format, salvaging reader, diff).
exo_add_gtest(test_project SOURCES test_results.cpp test_project_file.cpp test_project_salvage.cpp
              test_project_diff.cpp LIBS exo::project)
