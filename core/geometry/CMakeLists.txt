# Meshes of a device's parts and of the wearer's arm: loaded through assimp, reduced to mass
# properties by the divergence theorem. assimp is linked PRIVATE: no public header of this area
# includes it.
find_package(assimp 5.2 REQUIRED)
exo_core_area(geometry LIBS exo::common Eigen3::Eigen PRIVATE_LIBS assimp::assimp)
