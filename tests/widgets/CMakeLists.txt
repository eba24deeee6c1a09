exo_add_qtest(test_widgets SOURCES test_widgets.cpp LIBS exo::widgets)
exo_add_qtest(test_measure_overlay SOURCES test_measure_overlay.cpp LIBS exo::widgets)
target_include_directories(test_measure_overlay PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)  # the private overlay header
# The marker sheet's pages are read back with the imaging area's detector (sheet_detect.cpp, the
# one file that sees OpenCV and the area's internal header) and, when installed, poppler-utils.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs aruco)
exo_add_qtest(test_marker_sheet_page SOURCES test_marker_sheet_page.cpp sheet_detect.cpp
              LIBS exo::widgets exo::test_support ${OpenCV_LIBS})
target_include_directories(test_marker_sheet_page SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(test_marker_sheet_page PRIVATE ${PROJECT_SOURCE_DIR}/core/imaging/src)
exo_add_qtest(test_mechanism_view SOURCES test_mechanism_view.cpp LIBS exo::widgets)
# Issue 12: the 3D view's camera, pose and software renderer (offscreen), and its OpenGL
# renderer under Xvfb (the offscreen platform has no OpenGL in Qt 6.4): ctest runs that one
# through xvfb-run, which tools/bootstrap.sh installs.
exo_add_qtest(test_arm_view SOURCES test_arm_view.cpp LIBS exo::widgets)
target_compile_definitions(test_arm_view PRIVATE EXOSTUDIO_ASSET_DIR="${EXOSTUDIO_ASSET_DIR}")
find_program(XVFB_RUN xvfb-run REQUIRED)
add_executable(test_arm_view_gl test_arm_view_gl.cpp)
set_target_properties(test_arm_view_gl PROPERTIES AUTOMOC ON)
target_include_directories(test_arm_view_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_arm_view_gl PRIVATE exo::widgets Qt6::Test)
target_compile_definitions(test_arm_view_gl PRIVATE EXOSTUDIO_ASSET_DIR="${EXOSTUDIO_ASSET_DIR}")
exo_set_warnings(test_arm_view_gl)
add_test(NAME test_arm_view_gl
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1366x768x24" $<TARGET_FILE:test_arm_view_gl>)
set_tests_properties(test_arm_view_gl PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
