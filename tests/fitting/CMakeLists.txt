exo_add_gtest(test_fitting SOURCES test_fit.cpp test_fit_warnings.cpp test_fitter_units.cpp LIBS exo::fitting)
