# exo_set_warnings(target): the project's warning set, errors when EXOSTUDIO_WERROR is on.
function(exo_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                         # GCC 12 false positive in std::string concatenation at -O3 (GCC bug 105329)
                         -Wno-restrict)
  if(EXOSTUDIO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
