exo_add_qtest(test_widgets SOURCES test_widgets.cpp LIBS exo::widgets)
