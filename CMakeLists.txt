cmake_minimum_required(VERSION 3.20)
project(rdfl VERSION 0.1.0 LANGUAGES CXX)

# Release by default, for tests too: Jet code is 10-50x slower unoptimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RDFL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RDFL_BUILD_TESTS "Build the unit tests" ON)
option(RDFL_BUILD_BENCHMARKS "Build the Google Benchmark kernels (if found)" ON)
option(RDFL_WITH_MPI "Spread rdfl sweep over MPI ranks under mpirun/srun (if MPI is found)" ON)
option(RDFL_PYTHON "Build the Python module `import rdfl` (if pybind11 and Python 3 with NumPy are found)" ON)

# ccache, with paths rewritten relative to this source tree (base_dir) and the build
# directory left out of the hash, so that a fresh clone in another folder (CI) reuses the
# objects an earlier clone compiled. Settings the user exported win.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(RDFL_CCACHE_ENV)
  if(NOT DEFINED ENV{CCACHE_BASEDIR})
    list(APPEND RDFL_CCACHE_ENV "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}")
  endif()
  if(NOT DEFINED ENV{CCACHE_NOHASHDIR} AND NOT DEFINED ENV{CCACHE_HASHDIR})
    list(APPEND RDFL_CCACHE_ENV "CCACHE_NOHASHDIR=1")
  endif()
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env ${RDFL_CCACHE_ENV} ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(RDFL_SANITIZE)
  # -O1 after the build type's -O3: what the ASan documentation recommends, and it halves
  # the sanitized build (UBSan's checks make -O3 compile slowly: 108 s vs 240 s for
  # solvers/soft_lqr.cc, measured for issue 28).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
include(cmake/SuiteSparse.cmake)
# MPI is optional: found -> rdfl sweep runs over the ranks when launched by mpirun/srun
# (docs/distributed.md); not found or RDFL_WITH_MPI=OFF -> the tool is unchanged.
if(RDFL_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the removed C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    message(STATUS "MPI ${MPI_CXX_VERSION} found: rdfl sweep runs over MPI ranks (${MPIEXEC_EXECUTABLE})")
  else()
    message(STATUS "MPI not found: rdfl sweep is single-process (install libopenmpi-dev for MPI sweeps)")
  endif()
endif()

# ceres/jet.h is header-only and needs only Eigen; find_package(Ceres) would link
# libceres with glog/gflags and define global SuiteSparse targets, so we only locate the header.
find_path(CERES_JET_INCLUDE_DIR ceres/jet.h REQUIRED)

add_subdirectory(core)
add_subdirectory(autodiff)
add_subdirectory(solvers)
add_subdirectory(domains)
add_subdirectory(experiments)
include(cmake/rdflSharedLibrary.cmake)  # librdfl.so = rdfl::rdfl, install rules, package config

if(RDFL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# The Python bindings (docs/python.md) sit on top of librdfl.so; nothing else refers to them.
# In a sanitized build the module is instrumented too, and only the python_asan test runs
# it (python/CMakeLists.txt: the ASan runtime preloaded into the uninstrumented python3).
if(RDFL_PYTHON)
  include(cmake/FindRdflPython.cmake)
  if(RDFL_PYTHON_FOUND)
    add_subdirectory(python)
  endif()
endif()
