# The imaging tests render their own images with OpenCV (synthetic side views, then noise,
# blur, perspective and occlusion), so they link OpenCV and see the area's internal header.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio aruco)
file(GLOB imaging_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
exo_add_gtest(test_imaging SOURCES ${imaging_tests} degrade.cpp LIBS exo::imaging ${OpenCV_LIBS})
target_include_directories(test_imaging SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(test_imaging PRIVATE ${PROJECT_SOURCE_DIR}/core/imaging/src)
