# A C++ program that uses the installed visualservo library, without Python.
cmake_minimum_required(VERSION 3.18)
project(visualservo_consumer LANGUAGES CXX)
find_package(visualservo 0.1 REQUIRED)
add_executable(stereo_example main.cpp)
target_link_libraries(stereo_example PRIVATE visualservo::visualservo)
