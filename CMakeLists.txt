cmake_minimum_required(VERSION 3.18)
# The one version of the project, in the VERSION file: read here (the CMake package's version,
# visualservo/_version.py of the Python module) and by scikit-build-core (the wheel's metadata).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" _vs_version LIMIT_COUNT 1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS VERSION)
project(visualservo VERSION ${_vs_version} LANGUAGES CXX)

# ---------------------------------------------------------------------------------------------
# Options. Built by scikit-build-core (pip install .) only the Python module is installed; built
# on its own, the C++ library, its CMake package, the Python module and the C++ tests.
# ---------------------------------------------------------------------------------------------
if(SKBUILD)
  set(_vs_default_tests OFF)
else()
  set(_vs_default_tests ON)
endif()
option(VISUALSERVO_BUILD_PYTHON "Build the pybind11 module visualservo._core" ON)
option(VISUALSERVO_BUILD_TESTS "Build the GoogleTest suite" ${_vs_default_tests})
option(VISUALSERVO_BUILD_BENCHMARKS "Build benchmarks/ (never installed)" ${_vs_default_tests})
option(VISUALSERVO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Build speed (a first `pip install .` compiles everything). Precompiled headers: Eigen and the
# standard library for the core, pybind11 as well for the module when its units are not in
# unity groups (VISUALSERVO_UNITY_BINDINGS below); off by default under ccache,
# which does not cache units that use a precompiled header unless told to be sloppy about them.
# Unity builds of the core library: a few units that share their Eigen instantiations (189
# instead of 218 CPU-s of a first build), off by default because GCC then inlines differently and
# the simulated loop ran 3-6 % slower; CI's C++ builds use them (faster, and the sources stay
# unity-clean).
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(_vs_default_pch OFF)
else()
  set(_vs_default_pch ON)
endif()
option(VISUALSERVO_PRECOMPILE_HEADERS "Precompile Eigen, pybind11 and standard headers"
       ${_vs_default_pch})
set(_vs_default_unity OFF)
option(VISUALSERVO_UNITY_BUILD "Compile the core library as unity batches"
       ${_vs_default_unity})
# Unity groups for the core's cold areas only (one per area: core, estimation, robots, the
# photometric and options part of simulation); the units of the simulated loop (camera,
# control, features, geometry, servo, the servo simulation) stay one per file, so the loop's
# code is compiled as before (camera and geometry grouped as well saved about 9 CPU-s but ran
# some rows of the simulated loop 3-5 % slower).
option(VISUALSERVO_UNITY_COLD "Compile the core's cold areas as one unity group each" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# GCC collects its garbage from a heap of 128 MB on (its default for a machine of 1 GB or more):
# a template-heavy unit here allocates about 1 GB and spent about 7 % of its time collecting.
# From 1 GB on it collects almost never (about 1.0-1.5 GB per compiler process, two at a time);
# -pipe passes the assembly through a pipe instead of a temporary file.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-pipe --param=ggc-min-heapsize=1048576)
  add_link_options(--param=ggc-min-heapsize=1048576)
endif()

# ---------------------------------------------------------------------------------------------
# Eigen: from the cmeel-eigen Python package (pip's build requirement) when it is there, else a
# system Eigen (e.g. Debian's libeigen3-dev) or one given with -DEigen3_DIR / CMAKE_PREFIX_PATH.
# ---------------------------------------------------------------------------------------------
find_package(Python COMPONENTS Interpreter QUIET)
if(Python_Interpreter_FOUND)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
    OUTPUT_VARIABLE _vs_cmeel_prefix
    OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET
    RESULT_VARIABLE _vs_cmeel_result)
  if(_vs_cmeel_result EQUAL 0 AND EXISTS "${_vs_cmeel_prefix}")
    list(APPEND CMAKE_PREFIX_PATH "${_vs_cmeel_prefix}")
  endif()
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
message(STATUS "visualservo: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
if(SKBUILD)  # pip: a persistent build tree across isolated build environments
  include("${PROJECT_SOURCE_DIR}/cmake/StageIncludes.cmake")
  visualservo_stage_includes(Eigen3::Eigen eigen3 "${Eigen3_VERSION}")
endif()

# ---------------------------------------------------------------------------------------------
# The C++ core library: one .cpp per concept under cpp/src/<area>/.
# ---------------------------------------------------------------------------------------------
file(GLOB_RECURSE VISUALSERVO_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cpp/src/*.cpp")
add_library(visualservo STATIC ${VISUALSERVO_SOURCES})
add_library(visualservo::visualservo ALIAS visualservo)
target_include_directories(visualservo PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>"
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(visualservo PUBLIC Eigen3::Eigen)
target_compile_features(visualservo PUBLIC cxx_std_17)
find_package(Threads REQUIRED)
target_link_libraries(visualservo PUBLIC Threads::Threads)

set(VISUALSERVO_WARNINGS -Wall -Wextra)
target_compile_options(visualservo PRIVATE ${VISUALSERVO_WARNINGS})
# The headers nearly every unit of the core parses (Eigen's dense modules, the standard ones).
set(VISUALSERVO_PCH_HEADERS
  <Eigen/Cholesky> <Eigen/Core> <Eigen/Eigenvalues> <Eigen/Geometry> <Eigen/LU> <Eigen/SVD>
  <algorithm> <cmath> <limits> <memory> <optional> <sstream> <string> <utility> <vector>)
if(VISUALSERVO_PRECOMPILE_HEADERS)
  target_precompile_headers(visualservo PRIVATE ${VISUALSERVO_PCH_HEADERS})
endif()
if(VISUALSERVO_UNITY_BUILD)
  # Batches of about 8 sources: few enough to share the instantiations, enough to keep both
  # cores busy.
  set_target_properties(visualservo PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
elseif(VISUALSERVO_UNITY_COLD)
  set_target_properties(visualservo PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(_vs_source IN LISTS VISUALSERVO_SOURCES)
    file(RELATIVE_PATH _vs_rel "${PROJECT_SOURCE_DIR}/cpp/src" "${_vs_source}")
    if(_vs_rel MATCHES "^(core|estimation|robots)/")
      string(REGEX REPLACE "/.*" "" _vs_area "${_vs_rel}")
      set_source_files_properties("${_vs_source}" PROPERTIES UNITY_GROUP "core_${_vs_area}")
    elseif(_vs_rel MATCHES "^simulation/(photometric_simulation|simulation_options|simulation_status)")
      set_source_files_properties("${_vs_source}" PROPERTIES UNITY_GROUP core_simulation)
    endif()
  endforeach()
endif()
if(VISUALSERVO_SANITIZE)
  set(_vs_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(visualservo PUBLIC ${_vs_san})
  target_link_options(visualservo PUBLIC ${_vs_san})
endif()

# ---------------------------------------------------------------------------------------------
# Python module visualservo._core: one bind_<area>.cpp per area, called from module.cpp.
# ---------------------------------------------------------------------------------------------
if(VISUALSERVO_BUILD_PYTHON)
  if(NOT SKBUILD AND Python_Interpreter_FOUND AND NOT pybind11_DIR)
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c "import pybind11; print(pybind11.get_cmake_dir())"
      OUTPUT_VARIABLE _vs_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_vs_pybind11_dir)
      set(pybind11_DIR "${_vs_pybind11_dir}")
    endif()
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  if(SKBUILD)
    visualservo_stage_includes(pybind11::pybind11_headers pybind11 "${pybind11_VERSION}")
  endif()
  file(GLOB VISUALSERVO_BINDINGS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/bindings/*.cpp")
  pybind11_add_module(_core ${VISUALSERVO_BINDINGS})
  target_link_libraries(_core PRIVATE visualservo)
  target_compile_options(_core PRIVATE ${VISUALSERVO_WARNINGS})
  option(VISUALSERVO_UNITY_BINDINGS "Compile the bindings as two unity groups" ON)
  # A precompiled header for the bindings pays for eleven units, not for two: it took 10.5
  # CPU-s to build and saved 1.5 s in each unity group.
  if(VISUALSERVO_PRECOMPILE_HEADERS AND NOT VISUALSERVO_UNITY_BINDINGS)
    # pybind11 first: Python.h must come before the standard headers.
    target_precompile_headers(_core PRIVATE <pybind11/pybind11.h> <pybind11/eigen.h>
                              <pybind11/numpy.h> <pybind11/stl.h> ${VISUALSERVO_PCH_HEADERS})
  endif()
  # The bindings stay with pybind11's link-time optimisation (without it each unit generates its
  # own code for the same pybind11 templates: bind_servo.cpp took 23 CPU-s at -O2 against 12 s
  # compiled for LTO, -O1 18 s, -Os no less), and are compiled in two unity groups of about the
  # same cost, so that the templates every area instantiates (class_, def, the casters) are
  # parsed and instantiated twice instead of eleven times (benchmarks/README.md, "Build time").
  if(VISUALSERVO_UNITY_BINDINGS)
    set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    foreach(_vs_binding IN LISTS VISUALSERVO_BINDINGS)
      get_filename_component(_vs_name "${_vs_binding}" NAME_WE)
      if(_vs_name MATCHES "^(bind_features|bind_servo|bind_camera|bind_geometry|module)$")
        set_source_files_properties("${_vs_binding}" PROPERTIES UNITY_GROUP bindings_a)
      else()
        set_source_files_properties("${_vs_binding}" PROPERTIES UNITY_GROUP bindings_b)
      endif()
    endforeach()
  endif()
  # visualservo.__version__, generated from the VERSION file next to the module.
  set(_vs_version_py "${PROJECT_BINARY_DIR}/python/visualservo/_version.py")
  file(CONFIGURE OUTPUT "${_vs_version_py}"
       CONTENT "\"\"\"The version of visualservo (generated by CMake from VERSION).\"\"\"\n\n__version__ = \"@PROJECT_VERSION@\"\n"
       @ONLY)
  if(SKBUILD)
    install(TARGETS _core LIBRARY DESTINATION visualservo)
    install(FILES "${_vs_version_py}" DESTINATION visualservo)
  else()
    # In a plain build, put the module next to the Python sources' copy in the build tree.
    set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                           "${PROJECT_BINARY_DIR}/python/visualservo")
  endif()
endif()

# benchmarks/: visualservo_bench and the build-tree module visualservo._bench (not installed).
if(VISUALSERVO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# ---------------------------------------------------------------------------------------------
# C++ tests: one file per concept under tests/cpp/, one GoogleTest binary.
# ---------------------------------------------------------------------------------------------
if(VISUALSERVO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB VISUALSERVO_TESTS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/cpp/*.cpp")
  add_executable(visualservo_tests ${VISUALSERVO_TESTS})
  target_link_libraries(visualservo_tests PRIVATE visualservo GTest::gtest GTest::gtest_main)
  target_compile_options(visualservo_tests PRIVATE ${VISUALSERVO_WARNINGS})
  include(GoogleTest)
  gtest_discover_tests(visualservo_tests DISCOVERY_TIMEOUT 60)
endif()

# ---------------------------------------------------------------------------------------------
# Install the C++ library as a CMake package: find_package(visualservo) and
# target_link_libraries(app visualservo::visualservo). Not part of the Python wheel.
# ---------------------------------------------------------------------------------------------
if(NOT SKBUILD)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS visualservo EXPORT visualservoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/visualservo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT visualservoTargets NAMESPACE visualservo::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/visualservo)
  configure_package_config_file(cmake/visualservoConfig.cmake.in
    "${PROJECT_BINARY_DIR}/visualservoConfig.cmake"
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/visualservo)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/visualservoConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/visualservoConfig.cmake"
                "${PROJECT_BINARY_DIR}/visualservoConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/visualservo)
endif()
