exo_add_qtest(test_widgets SOURCES test_widgets.cpp LIBS exo::widgets)
exo_add_qtest(test_measure_overlay SOURCES test_measure_overlay.cpp LIBS exo::widgets)
target_include_directories(test_measure_overlay PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)  # the private overlay header
