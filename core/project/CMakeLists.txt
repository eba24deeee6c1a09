# What the studio shows about a project, derived from it part by part (Qt-free): load, curve and
# metrics, sensitivities, range of motion, torque-side limits. The studio's document and the
# benchmarks use it; it depends on config (the project), torque, rom and anthropometry.
exo_core_area(project LIBS exo::config exo::torque exo::rom exo::anthropometry exo::common)
