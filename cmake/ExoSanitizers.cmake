# Sanitizers for the whole build: EXOSTUDIO_SANITIZE=ON (or "address") builds with
# AddressSanitizer + UndefinedBehaviorSanitizer, "thread" with ThreadSanitizer; any report
# aborts the test that caused it (tools/bootstrap.sh test runs both).
if(EXOSTUDIO_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
elseif(EXOSTUDIO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
