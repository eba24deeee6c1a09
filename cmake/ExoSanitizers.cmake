# Sanitizers for the whole build: EXOSTUDIO_SANITIZE=ON (or "address") builds with
# AddressSanitizer + UndefinedBehaviorSanitizer, "thread" with ThreadSanitizer; any report
# aborts the test that caused it (tools/bootstrap.sh test runs both).
if(EXOSTUDIO_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
elseif(EXOSTUDIO_SANITIZE)
  # -g1: line tables for the reports' stack traces, without the full debug information that
  # makes the build and its links slower (CI time, docs/decisions.md D-CI-1).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
