# exo_core_area(name LIBS ... PRIVATE_LIBS ...): one core/ area as a static library exo_<name>
# (alias exo::<name>) from every src/*.cpp, public headers in include/exo/<name>/. Registers the
# library in the global property EXO_CORE_LIBS so the CLI can link every area that exists.
function(exo_core_area name)
  cmake_parse_arguments(ARG "" "" "LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(exo_${name} STATIC ${sources})
  add_library(exo::${name} ALIAS exo_${name})
  target_include_directories(exo_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(exo_${name} PUBLIC ${ARG_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  exo_set_warnings(exo_${name})
  set_property(GLOBAL APPEND PROPERTY EXO_CORE_LIBS exo::${name})
endfunction()

# exo_add_areas(a b c): add_subdirectory for each, in order; a missing area is an error (a
# misspelt or deleted area must not silently drop its library and its tests).
macro(exo_add_areas)
  foreach(dir ${ARGN})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      message(FATAL_ERROR "core area '${dir}' has no ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    endif()
    add_subdirectory(${dir})
  endforeach()
endmacro()

# exo_add_present_subdirs(a b c): add_subdirectory for each that has a CMakeLists.txt, in order.
macro(exo_add_present_subdirs)
  foreach(dir ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endmacro()
