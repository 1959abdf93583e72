# libFuzzer harnesses for the parsers of untrusted text: P(w) specs, --config files,
# Matrix Market files and sweep folders (manifest + rows). A standalone project because libFuzzer needs clang:
#   cmake -S test/fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build/fuzz && build/fuzz/fuzz_pw_spec test/fuzz/corpus/pw_spec
# test/fuzz/run_fuzzers.sh does this and runs each for a given time (ctest: fuzz_short).
# The main build replays the checked-in corpora with g++ (ctest: fuzz_corpus_*).
cmake_minimum_required(VERSION 3.20)
project(rdfl_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "test/fuzz needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(RDFL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)
add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=fuzzer,address,undefined)
include_directories(${RDFL_ROOT})

set(parsers ${RDFL_ROOT}/core/parse.cc ${RDFL_ROOT}/core/preference.cc ${RDFL_ROOT}/core/pw_spec.cc
  ${RDFL_ROOT}/core/quadrature_rules.cc)
add_executable(fuzz_pw_spec fuzz_pw_spec.cc ${parsers})
target_link_libraries(fuzz_pw_spec PRIVATE Eigen3::Eigen)
add_executable(fuzz_config fuzz_config.cc ${parsers} ${RDFL_ROOT}/core/domain_config.cc
  ${RDFL_ROOT}/experiments/cli/config_file.cc)
target_link_libraries(fuzz_config PRIVATE Eigen3::Eigen Boost::program_options)
add_executable(fuzz_matrix_market fuzz_matrix_market.cc ${RDFL_ROOT}/domains/file/matrix_market.cc
  ${RDFL_ROOT}/core/regular_file.cc ${RDFL_ROOT}/core/parse.cc)
target_link_libraries(fuzz_matrix_market PRIVATE Eigen3::Eigen)
# What plot, select-lambda, merge and sweep --resume read from a sweep folder.
add_executable(fuzz_sweep_rows fuzz_sweep_rows.cc ${parsers} ${RDFL_ROOT}/core/regular_file.cc
  ${RDFL_ROOT}/experiments/sweep/row_schema.cc ${RDFL_ROOT}/experiments/sweep/definition_cells.cc
  ${RDFL_ROOT}/experiments/sweep/cell_key.cc ${RDFL_ROOT}/experiments/method/mo_metrics.cc
  ${RDFL_ROOT}/experiments/report/aggregate.cc ${RDFL_ROOT}/experiments/report/metrics_table.cc)
target_link_libraries(fuzz_sweep_rows PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
# The command-line harness (fuzz_cli.cc) needs the whole engine; it is replayed over its
# corpus by the main build (ctest fuzz_corpus_cli), not built here.
