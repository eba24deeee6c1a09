# Tests mirror core/ and widgets/. Each folder is added when present.
exo_add_present_subdirs(common anthropometry torque rom control config geometry imaging)
if(EXOSTUDIO_BUILD_APPS)
  exo_add_present_subdirs(cli)
endif()
if(EXOSTUDIO_BUILD_GUI)
  exo_add_present_subdirs(widgets app)
endif()
