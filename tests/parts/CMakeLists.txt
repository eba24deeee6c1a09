exo_add_gtest(test_parts SOURCES test_mesh_part.cpp LIBS exo::parts)
