# samples/library — a program of its own that links the installed rodforge package (README.md).
cmake_minimum_required(VERSION 3.22)
project(pendulum_controller LANGUAGES CXX)
find_package(rodforge REQUIRED)
add_executable(pendulum_controller pendulum_controller.cpp)
target_link_libraries(pendulum_controller PRIVATE rodforge::simulation)
