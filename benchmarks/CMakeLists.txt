# benchmarks/: speed figures, never installed. visualservo_bench prints the C++ figures;
# visualservo._bench (with the Python module) gives them to `python benchmarks/python/bench.py`.
add_library(visualservo_benchmarks STATIC control_iteration.cpp estimation_timing.cpp
                                          photometric_timing.cpp reference_tasks.cpp
                                          simulation_timing.cpp)
target_link_libraries(visualservo_benchmarks PUBLIC visualservo)
target_compile_options(visualservo_benchmarks PRIVATE ${VISUALSERVO_WARNINGS})

add_executable(visualservo_bench main.cpp)
target_link_libraries(visualservo_bench PRIVATE visualservo_benchmarks)
target_compile_options(visualservo_bench PRIVATE ${VISUALSERVO_WARNINGS})

if(VISUALSERVO_BUILD_PYTHON)
  pybind11_add_module(_bench module.cpp)
  target_link_libraries(_bench PRIVATE visualservo_benchmarks)
  target_compile_options(_bench PRIVATE ${VISUALSERVO_WARNINGS})
  set_target_properties(_bench PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                          "${PROJECT_BINARY_DIR}/python/visualservo")
endif()

# ViSP side by side (benchmarks/visp/): only when ViSP is installed (Debian's libvisp-dev); CI
# does not install it and builds without it. Its own directory, because ViSP's CMake
# configuration changes CMAKE_CXX_FLAGS (-fopenmp) for the directory that finds it.
add_subdirectory(visp)
