# The meshes in assets/meshes are tools/make_meshes.py's output byte for byte (the script writes
# to a temporary directory and compares), and every one loads through core/geometry closed and
# outward (issue 12, docs/decisions.md D-ASSET-5).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Assets.MeshesMatchTheScript
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/make_meshes.py --check
                 ${EXOSTUDIO_ASSET_DIR}/meshes)
# The check itself fails on a directory without the meshes (it names every missing file).
add_test(NAME Assets.CheckFailsOnMissingMeshes
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/make_meshes.py --check
                 ${EXOSTUDIO_ASSET_DIR}/presets)
set_tests_properties(Assets.MeshesMatchTheScript Assets.CheckFailsOnMissingMeshes
                     PROPERTIES LABELS core)
set_tests_properties(Assets.CheckFailsOnMissingMeshes PROPERTIES WILL_FAIL TRUE)
exo_add_gtest(test_assets SOURCES test_meshes_load.cpp LIBS exo::geometry)
