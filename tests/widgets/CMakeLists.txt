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
