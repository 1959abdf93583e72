# One static library per folder, each linking only the folders below it (docs/architecture.md,
# "Targets"); test/check_layering.py checks every #include against the same graph:
#   rdfl_io        ← core                       JSON output, atomic files, output folders, version stamp
#   rdfl_method    ← io, domains, autodiff, solvers, core   the paper's method
#   rdfl_api       ← method                     settings → JSON, shared by the CLI and python/
#   rdfl_sweep     ← method                     sweep grids, the results store, the runner
#   rdfl_report    ← method                     aggregation, figures
#   rdfl_reproduce ← sweep, report              the paper's experiments as cached sweeps
#   rdfl_cli       ← api, sweep, report, reproduce   the rdfl commands
add_library(rdfl_io io/file_output.cc io/json_io.cc io/version.cc)
# GitCommit() and RdflVersion() (version.cc) from a header regenerated at every build, not at configure.
set(RDFL_GIT_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated/rdfl_git_commit.h)
add_custom_target(rdfl_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${RDFL_GIT_COMMIT_HEADER} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitCommit.cmake
  BYPRODUCTS ${RDFL_GIT_COMMIT_HEADER} COMMENT "" VERBATIM)
add_dependencies(rdfl_io rdfl_git_commit)
target_include_directories(rdfl_io PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(rdfl_io PUBLIC rdfl_core nlohmann_json::nlohmann_json)

add_library(rdfl_method
  method/decision_domain_lqr.cc method/decision_domain_tabular.cc method/deployment.cc method/lqr_gradcheck.cc
  method/gradcheck.cc method/lqr_objective.cc method/training.cc method/objective.cc method/objective_terms.cc method/pw_schedule.cc
  method/quadrature_error.cc method/solver_settings.cc method/basis_returns.cc method/mo_metrics.cc
  method/result_json.cc method/gradcheck_report_json.cc method/method_settings.cc
  method/zero_gradient_note.cc method/regret.cc method/regret_json.cc method/regret_reference.cc
  method/worst_regret.cc)
target_link_libraries(rdfl_method PUBLIC rdfl_io rdfl_domains rdfl_autodiff rdfl_solvers rdfl_core
  nlohmann_json::nlohmann_json Threads::Threads)

add_library(rdfl_api api/allocator.cc api/settings.cc api/train_settings.cc api/gradcheck_json.cc
  api/evaluate_json.cc api/export_problem.cc)
target_link_libraries(rdfl_api PUBLIC rdfl_method Boost::program_options)

add_library(rdfl_sweep
  sweep/cell_claims.cc sweep/folder_lock.cc sweep/input_fingerprint.cc sweep/progress.cc sweep/results_store.cc
  sweep/row_schema.cc sweep/run_sweep.cc sweep/sweep_definition.cc
  sweep/flat_row.cc sweep/sweep_completeness.cc sweep/merge_shards.cc sweep/definition_cells.cc sweep/cell_key.cc)
target_link_libraries(rdfl_sweep PUBLIC rdfl_method)

add_library(rdfl_report
  report/aggregate.cc report/gnuplot.cc report/simplex_plot.cc report/metrics_table.cc
  report/method_style.cc report/figure_index.cc report/returns_figure.cc report/verdicts.cc
  report/separating_digits.cc report/lambda_selection.cc)
target_link_libraries(rdfl_report PUBLIC rdfl_method)

add_library(rdfl_reproduce reproduce/reproduce.cc reproduce/figures.cc reproduce/lqr_rows.cc
  reproduce/table_settings.cc reproduce/evidence_map.cc reproduce/replication.cc)
target_link_libraries(rdfl_reproduce PUBLIC rdfl_sweep rdfl_report)

add_library(rdfl_cli cli/parse_flags.cc cli/help.cc cli/cmd_domains.cc cli/cmd_quadrature.cc cli/config_file.cc
  cli/config_paths.cc cli/sweep_axes.cc cli/sweep_flags.cc cli/cmd_train.cc cli/cmd_evaluate.cc
  cli/cmd_gradcheck.cc cli/cmd_compare.cc cli/cmd_sweep.cc cli/cmd_merge.cc
  cli/cmd_plot.cc cli/cmd_bench.cc cli/bench_quadrature.cc cli/cmd_export.cc cli/cmd_reproduce.cc
  cli/cmd_front.cc cli/cmd_pareto.cc cli/front_output.cc cli/command_table.cc cli/interrupt.cc cli/regret_table.cc)
target_link_libraries(rdfl_cli PUBLIC rdfl_api rdfl_sweep rdfl_report rdfl_reproduce Boost::program_options)
# Sweeps over MPI ranks (sweep/mpi_sweep.h, docs/distributed.md): only mpi_sweep.cc
# includes mpi.h, and only cmd_sweep.cc sees RDFL_HAVE_MPI, so the rest of the build is
# the same with and without MPI.
if(MPI_CXX_FOUND)
  add_library(rdfl_sweep_mpi sweep/mpi_sweep.cc)
  target_link_libraries(rdfl_sweep_mpi PUBLIC rdfl_sweep PRIVATE MPI::MPI_CXX)
  target_link_libraries(rdfl_cli PUBLIC rdfl_sweep_mpi)
  set_source_files_properties(cli/cmd_sweep.cc PROPERTIES COMPILE_DEFINITIONS RDFL_HAVE_MPI)
endif()

add_executable(rdfl cli/main.cc)
# The engine as librdfl.so (cmake/rdflSharedLibrary.cmake), shared with plugins.
target_link_libraries(rdfl PRIVATE rdfl_shared Boost::program_options nlohmann_json::nlohmann_json)
set_target_properties(rdfl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(RDFL_BUILD_BENCHMARKS)
  # The oracle bound on reuse between preferences (docs/performance.md); no Google Benchmark needed.
  add_executable(rdfl_reuse_bound bench/reuse_bound.cc)
  target_link_libraries(rdfl_reuse_bound PRIVATE rdfl_api)
  set_target_properties(rdfl_reuse_bound PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(rdfl_benchmarks bench/gradient_benchmarks.cc)
    target_link_libraries(rdfl_benchmarks PRIVATE rdfl_method benchmark::benchmark)
    set_target_properties(rdfl_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    add_executable(rdfl_lqr_benchmarks bench/lqr_benchmarks.cc)
    target_link_libraries(rdfl_lqr_benchmarks PRIVATE rdfl_method benchmark::benchmark)
    set_target_properties(rdfl_lqr_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    add_executable(rdfl_hypervolume_benchmarks bench/hypervolume_benchmarks.cc)
    target_link_libraries(rdfl_hypervolume_benchmarks PRIVATE rdfl_method benchmark::benchmark)
    set_target_properties(rdfl_hypervolume_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    # Lockstep solves of a block of preferences against single-system GMRES (docs/performance.md).
    add_executable(rdfl_lockstep_benchmarks bench/lockstep_benchmarks.cc)
    target_link_libraries(rdfl_lockstep_benchmarks PRIVATE rdfl_api benchmark::benchmark)
    set_target_properties(rdfl_lockstep_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  else()
    message(STATUS "Google Benchmark not found: build/rdfl_benchmarks is skipped")
  endif()
endif()
