# The CMake entry point of `pip install .` (pyproject.toml: cmake.source-dir), a wrapper around the
# project's own CMakeLists.txt so that a second pip install recompiles only what changed.
#
# pip builds in a new isolated environment each time; scikit-build-core then clears the CMake
# cache and deletes the top-level CMakeFiles/ of the persistent build tree (build-pip/), where
# CMake keeps the object files of the targets defined at the top level. Added as a subdirectory,
# the project keeps its objects in build-pip/<tag>/visualservo/CMakeFiles/, which survive: with
# the build requirements' headers staged at fixed paths (cmake/StageIncludes.cmake), Ninja then
# finds the same commands and the same inputs, and rebuilds nothing that did not change.
cmake_minimum_required(VERSION 3.18)
project(visualservo_pip LANGUAGES NONE)
# pip shows the build's output only with -v: each compile announces itself on the terminal and
# in build-pip/<tag>/progress.log (cmake/pip/progress.sh), ahead of any launcher given.
get_filename_component(_vs_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
file(GLOB_RECURSE _vs_units "${_vs_root}/cpp/src/*.cpp")
# The core's cold areas compile as one unity group each (VISUALSERVO_UNITY_COLD).
list(FILTER _vs_units EXCLUDE REGEX
     "/cpp/src/(core|estimation|robots)/|/cpp/src/simulation/(photometric_simulation|simulation_options|simulation_status)")
list(LENGTH _vs_units _vs_total)
math(EXPR _vs_total "${_vs_total} + 4")
if(DEFINED VISUALSERVO_UNITY_BINDINGS AND NOT VISUALSERVO_UNITY_BINDINGS)
  file(GLOB _vs_bindings "${_vs_root}/bindings/*.cpp")
  list(LENGTH _vs_bindings _vs_binding_units)
  math(EXPR _vs_binding_units "${_vs_binding_units} + 1")  # and their precompiled header
else()
  set(_vs_binding_units 2)  # two unity groups
endif()
math(EXPR _vs_total "${_vs_total} + ${_vs_binding_units} + 1")  # and the core's precompiled header
set(_vs_progress_log "${CMAKE_CURRENT_BINARY_DIR}/progress.log")
file(WRITE "${_vs_progress_log}" "")
set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_CURRENT_SOURCE_DIR}/progress.sh" "${_vs_progress_log}"
                                "${_vs_total}" ${CMAKE_CXX_COMPILER_LAUNCHER})
message(STATUS "visualservo: compiling up to ${_vs_total} units, progress in ${_vs_progress_log}")
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_CURRENT_BINARY_DIR}/visualservo")
