# Angle measurement from photos and video through OpenCV (ArUco markers), the marker sheet and
# a synthetic side view for demos and tests. OpenCV is linked PRIVATE: no public header of this
# area includes it, so nothing else in the studio sees it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio aruco)
exo_core_area(imaging LIBS exo::common PRIVATE_LIBS ${OpenCV_LIBS})
target_include_directories(exo_imaging SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
