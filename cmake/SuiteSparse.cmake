# SuiteSparse 5.12 on Debian ships neither a CMake config nor pkg-config files:
# find the headers and libraries by hand and wrap them in one imported target.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
set(_rdfl_ss_libs umfpack klu btf cholmod amd camd colamd ccolamd suitesparseconfig)
set(SUITESPARSE_LIBRARIES "")
foreach(_lib IN LISTS _rdfl_ss_libs)
  find_library(SUITESPARSE_${_lib}_LIBRARY ${_lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
add_library(rdfl_suitesparse INTERFACE)
target_include_directories(rdfl_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(rdfl_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
