# The clinician's fitting (SPEC 9): from a wearer, a tool and a task angle, the settings to make
# on each seed device, the assist they give, what the device leaves the wearer, the warnings and
# a plain-language summary. Built on core/project's results (the engineer's views' own calls).
exo_core_area(fitting LIBS exo::project exo::config exo::torque exo::rom exo::anthropometry exo::common)
