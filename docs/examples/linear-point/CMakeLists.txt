# The linear-point example (a linear-Gaussian model class and its problem) built against
# an installed rdfl:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/rdfl/is/installed && cmake --build build
# Registering it as a domain is the LQR domain interface's job (not in this example yet).
cmake_minimum_required(VERSION 3.20)
project(linear_point LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)  # Jet code is much slower unoptimised
endif()

find_package(rdfl REQUIRED)
add_library(rdfl_linear_point MODULE linear_point.cc)
target_link_libraries(rdfl_linear_point PRIVATE rdfl::rdfl)
