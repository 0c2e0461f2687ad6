# C++ programs that use the installed visualservo library, without Python: the stereo check of
# main.cpp and the first servo loop of examples/cpp/ibvs_4pts.cpp.
cmake_minimum_required(VERSION 3.18)
project(visualservo_consumer LANGUAGES CXX)
find_package(visualservo 0.1 REQUIRED)
add_executable(stereo_example main.cpp)
target_link_libraries(stereo_example PRIVATE visualservo::visualservo)
add_executable(ibvs_4pts "${CMAKE_CURRENT_SOURCE_DIR}/../cpp/ibvs_4pts.cpp")
target_link_libraries(ibvs_4pts PRIVATE visualservo::visualservo)
