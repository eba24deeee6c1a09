# Tests mirror core/ and widgets/. Each folder is added when present.
add_subdirectory(support)
exo_add_areas(common geometry anthropometry parts torque rom control config project fitting imaging)
exo_add_present_subdirs(assets)  # the meshes tools/make_meshes.py writes
if(EXOSTUDIO_BUILD_APPS)
  exo_add_present_subdirs(cli)
endif()
if(EXOSTUDIO_FUZZ)
  exo_add_present_subdirs(fuzz)
endif()
if(EXOSTUDIO_BUILD_GUI)
  exo_add_present_subdirs(widgets app)
endif()
