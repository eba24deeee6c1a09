# A device part from a mesh file: the one place where the arm's parts meet core/geometry (and so
# assimp, linked PRIVATE there). anthropometry and config take the parts as plain data and never
# see a mesh (docs/decisions.md D-PART-1).
exo_core_area(parts LIBS exo::anthropometry exo::geometry exo::common)
