# The linear-point plugin (a linear-Gaussian model class, its problem and its LQR domain)
# built against an installed rdfl:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/rdfl/is/installed && cmake --build build
#   rdfl train --plugin build/librdfl_linear_point.so --domain linear-point --method rdf
cmake_minimum_required(VERSION 3.20)
project(linear_point LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)  # Jet code is much slower unoptimised
endif()

find_package(rdfl REQUIRED)
add_library(rdfl_linear_point MODULE linear_point.cc linear_point_domain.cc)
target_link_libraries(rdfl_linear_point PRIVATE rdfl::rdfl)
