# An out-of-tree rdfl domain plugin. Build against an installed rdfl:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/rdfl/is/installed && cmake --build build
#   rdfl --plugin build/librdfl_windy_corridor.so gradcheck --domain windy-corridor
cmake_minimum_required(VERSION 3.20)
project(windy_corridor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)  # Jet code is much slower unoptimised
endif()

find_package(rdfl REQUIRED)
# MODULE: a library to dlopen, never to link against.
add_library(rdfl_windy_corridor MODULE windy_corridor.cc)
target_link_libraries(rdfl_windy_corridor PRIVATE rdfl::rdfl)
