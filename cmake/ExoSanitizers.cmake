# ASan + UBSan for the whole build when EXOSTUDIO_SANITIZE is on; any report aborts the test.
if(EXOSTUDIO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
