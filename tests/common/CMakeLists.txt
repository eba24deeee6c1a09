exo_add_gtest(test_common SOURCES test_check.cpp test_atomic_file.cpp LIBS exo::common)
