# Precompiled Qt headers (docs/decisions.md D-CI-4). Qt's Widgets, Charts and Test headers are
# most of what a widget, studio or GUI-test file parses: about two thirds of its compile time.
# EXOSTUDIO_PCH (on by default) precompiles them once per library, and once for all the QtTest
# programs of a folder, which reuse the PCH of one small target (exo_qt_test_pch_FOLDER) built with the same Qt
# modules, so with the same Qt definitions (one such target per test folder). A compiler that cannot use a PCH reads the headers.
option(EXOSTUDIO_PCH "Precompile the Qt headers of the widgets, the studio and the GUI tests" ON)

set(EXO_QT_PCH_HEADERS <QtWidgets> <QtCharts> <QtSvg>)
set(EXO_QT_TEST_MODULES Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Test)

# exo_use_qt_pch(target): `target` compiles the Qt headers once for its own files.
function(exo_use_qt_pch target)
  if(EXOSTUDIO_PCH)
    target_precompile_headers(${target} PRIVATE ${EXO_QT_PCH_HEADERS})
  endif()
endfunction()

# exo_reuse_qt_test_pch(target): a QtTest program takes the GUI-test PCH of its folder. One per
# folder: Qt6::Test defines QT_TESTCASE_BUILDDIR as the folder's build directory, and GCC uses a
# PCH only where every macro it reads is defined the same.
function(exo_reuse_qt_test_pch target)
  if(NOT EXOSTUDIO_PCH)
    return()
  endif()
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(pch exo_qt_test_pch_${folder})
  if(NOT TARGET ${pch})
    # One file that includes nothing of its own: the target exists for its PCH. Its Qt modules
    # are every GUI test's (Widgets, Charts, Svg, OpenGL through exo::widgets; Test).
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${pch}.cpp "// the PCH of this folder's QtTest programs\n")
    add_library(${pch} STATIC ${CMAKE_CURRENT_BINARY_DIR}/${pch}.cpp)
    target_link_libraries(${pch} PRIVATE ${EXO_QT_TEST_MODULES})
    exo_set_warnings(${pch})
    target_precompile_headers(${pch} PRIVATE ${EXO_QT_PCH_HEADERS} <QtTest>)
  endif()
  # The same Qt modules as the PCH: the same include paths and QT_*_LIB definitions.
  target_link_libraries(${target} PRIVATE ${EXO_QT_TEST_MODULES})
  target_precompile_headers(${target} REUSE_FROM ${pch})
endfunction()

# exo_use_gtest_pch(target): a GoogleTest program with several files compiles gtest.h once.
function(exo_use_gtest_pch target)
  get_target_property(sources ${target} SOURCES)
  list(LENGTH sources count)
  if(EXOSTUDIO_PCH AND count GREATER 2)
    target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <string> <vector>)
  endif()
endfunction()
