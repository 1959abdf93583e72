find_package(doctest REQUIRED)
include(doctest)

# One test binary; doctest_discover_tests registers each TEST_CASE with ctest.
add_executable(rdfl_tests
  test_main.cc
  test_util.cc
  experiments/report/aggregate_test.cc
  experiments/report/separating_digits_test.cc
  experiments/method/zero_gradient_note_test.cc
  experiments/reproduce/replication_test.cc
  experiments/reproduce/evidence_map_test.cc
  solvers/backward_induction_test.cc
  domains/cancer_test.cc
  integration/cli_test.cc
  integration/cli_conventions_test.cc
  integration/cli_inputs_test.cc
  domains/domain_lifetime_test.cc
  experiments/method/solver_settings_test.cc
  domains/domain_gradients_test.cc
  domains/problem_instances_test.cc
  experiments/api/export_test.cc
  experiments/report/figures_test.cc
  experiments/method/training_test.cc
  experiments/method/training_stop_test.cc
  integration/interrupt_test.cc
  integration/gradcheck_schema_test.cc
  integration/documented_flags_test.cc
  experiments/method/pw_schedule_test.cc
  domains/mountain_car_test.cc
  domains/mountain_car_models_test.cc
  domains/navigation_test.cc
  core/parse_test.cc
  experiments/method/performance_equivalence_test.cc
  solvers/planner_test.cc
  solvers/policy_evaluation_test.cc
  solvers/ilu0_test.cc
  solvers/lockstep_gmres_test.cc
  core/pw_spec_test.cc
  core/quadrature_rules_test.cc
  core/adaptive_quadrature_rules_test.cc
  experiments/method/quadrature_error_test.cc
  core/scalar_agreement_test.cc
  autodiff/seeding_test.cc
  autodiff/taylor_test.cc
  autodiff/model_vjp_test.cc
  autodiff/shared_weights_vjp_test.cc
  solvers/soft_lqr_test.cc
  experiments/method/lqr_domain_test.cc
  domains/point_mass_test.cc
  fixtures/point_mass_lqr_task.cc
  solvers/lqr_workspace_test.cc
  domains/linear_point_example_test.cc
  experiments/sweep/sweep_test.cc
  experiments/sweep/sweep_store_test.cc
  experiments/method/mo_metrics_test.cc
  experiments/method/regret_test.cc
  experiments/method/worst_regret_test.cc
  domains/domain_defaults_test.cc
  experiments/sweep/sweep_rows_test.cc
  experiments/cli/sweep_axes_test.cc
  experiments/cli/front_output_test.cc
  integration/misuse_test.cc
  integration/output_paths_test.cc
  domains/toy_domain_test.cc
  solvers/exact_front_test.cc
  integration/reliability_test.cc
  experiments/method/health_bound_test.cc
  fixtures/high_precision_reference.cc
  fixtures/domain_preferences.cc
  fixtures/gradient_report.cc
  integration/trust_input_test.cc
  integration/quadrature_flags_test.cc
  integration/method_flags_test.cc
  solvers/gmres_test.cc
  autodiff/implicit_gradient_test.cc
  experiments/method/objective_test.cc
  experiments/method/objective_terms_test.cc
  solvers/sparse_lu_test.cc
  solvers/system_solver_test.cc)
target_link_libraries(rdfl_tests PRIVATE rdfl_cli doctest::doctest)
add_dependencies(rdfl_tests rdfl)
# The absolute paths the tests need (built binaries, plugins, this folder) are defined in
# one generated source, declared in test/test_paths.h: as compile definitions they would
# differ between two clones and make every test object a compiler-cache miss in a fresh
# clone (issue 28). RDFL_TEST_PATHS collects `name value` lines as targets are declared.
set(RDFL_TEST_PATHS "")
macro(rdfl_test_path name value)
  string(APPEND RDFL_TEST_PATHS "extern const char* const ${name};\nconst char* const ${name} = \"${value}\";\n")
endmacro()
rdfl_test_path(kRdflBinary "$<TARGET_FILE:rdfl>")
rdfl_test_path(kTestSourceDir "${CMAKE_CURRENT_SOURCE_DIR}")
if(RDFL_SANITIZE)
  # Under ASan the long grids run a sample of their cases (test_util.h: kSanitized).
  target_compile_definitions(rdfl_tests PRIVATE RDFL_SANITIZED)
endif()
# rdfl sweep under mpirun (experiments/sweep/mpi_sweep.h), only when CMake found MPI.
if(MPI_CXX_FOUND)
  target_sources(rdfl_tests PRIVATE experiments/sweep/mpi_sweep_test.cc)
  rdfl_test_path(kMpiexec "${MPIEXEC_EXECUTABLE}")
endif()
doctest_discover_tests(rdfl_tests)
# A test case's doctest suite is its ctest label; the labels say which CI phase runs it
# (docs/reliability.md, "Which tests run where"): `statistical` (many random points, checks
# numbers) and `end_to_end` (long runs of the binary) run in the normal phase only.
include(${PROJECT_SOURCE_DIR}/cmake/DoctestSuiteLabels.cmake)
rdfl_doctest_suite_labels(rdfl_tests SUITES statistical end_to_end)

# Domain plugins (core/plugin_loader.h, docs/writing-a-domain.md). The fixtures are one
# source compiled once per refusal case; the docs example is also built in-tree so the
# fast tests need no install. The rdfl binary loads them all (see core/plugin_loader_test.cc).
target_sources(rdfl_tests PRIVATE domains/file_domain_test.cc core/plugin_loader_test.cc core/plugin_validation_test.cc
  core/transition_writer_test.cc domains/domain_options_test.cc)
set(RDFL_FIXTURE_NAME_bad_version BadVersion)
set(RDFL_FIXTURE_NAME_no_entry NoEntry)
set(RDFL_FIXTURE_NAME_duplicate Duplicate)
set(RDFL_FIXTURE_NAME_throws Throws)
set(RDFL_FIXTURE_NAME_bad_models BadModels)
set(RDFL_FIXTURE_NAME_throwing Throwing)
foreach(kind IN ITEMS bad_version no_entry duplicate throws bad_models throwing)
  add_library(rdfl_plugin_fixture_${kind} MODULE fixtures/plugin_fixtures.cc)
  target_compile_definitions(rdfl_plugin_fixture_${kind} PRIVATE RDFL_FIXTURE_${kind})
  target_link_libraries(rdfl_plugin_fixture_${kind} PRIVATE rdfl::rdfl)
  rdfl_test_path(kPluginFixture${RDFL_FIXTURE_NAME_${kind}} "$<TARGET_FILE:rdfl_plugin_fixture_${kind}>")
  add_dependencies(rdfl_tests rdfl_plugin_fixture_${kind})
endforeach()
# An LQR domain from a plugin (test/core/plugin_lqr_test.cc).
add_library(rdfl_plugin_lqr_fixture MODULE fixtures/plugin_lqr_fixture.cc)
target_link_libraries(rdfl_plugin_lqr_fixture PRIVATE rdfl::rdfl)
rdfl_test_path(kPluginLqrFixture "$<TARGET_FILE:rdfl_plugin_lqr_fixture>")
add_dependencies(rdfl_tests rdfl_plugin_lqr_fixture)
target_sources(rdfl_tests PRIVATE core/plugin_lqr_test.cc)
add_library(rdfl_plugin_linear_point MODULE ${PROJECT_SOURCE_DIR}/docs/examples/linear-point/linear_point.cc
            ${PROJECT_SOURCE_DIR}/docs/examples/linear-point/linear_point_domain.cc)
target_link_libraries(rdfl_plugin_linear_point PRIVATE rdfl::rdfl)
rdfl_test_path(kPluginLinearPoint "$<TARGET_FILE:rdfl_plugin_linear_point>")
add_dependencies(rdfl_tests rdfl_plugin_linear_point)

add_library(rdfl_plugin_windy_corridor MODULE ${PROJECT_SOURCE_DIR}/docs/examples/windy-corridor/windy_corridor.cc)
target_link_libraries(rdfl_plugin_windy_corridor PRIVATE rdfl::rdfl)
rdfl_test_path(kPluginWindyCorridor "$<TARGET_FILE:rdfl_plugin_windy_corridor>")
add_dependencies(rdfl_tests rdfl_plugin_windy_corridor)
# The gradient checker's sweep over every domain runs the example plugin in-process: its
# source is compiled into the test binary and its entry point called directly.
target_sources(rdfl_tests PRIVATE experiments/method/gradcheck_test.cc ${PROJECT_SOURCE_DIR}/docs/examples/windy-corridor/windy_corridor.cc)
# The example against the installed package (cmake --install into a temporary prefix).
add_test(NAME plugin_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(plugin_out_of_tree PROPERTIES TIMEOUT 400 LABELS plugin RESOURCE_LOCK rdfl_install)  # both run cmake --install on this build
# docs/examples/linear-point (an LQR model class) against the installed package.
add_test(NAME linear_point_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/linear_point_out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(linear_point_out_of_tree PROPERTIES TIMEOUT 400 LABELS plugin RESOURCE_LOCK rdfl_install)

file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.cc
  CONTENT "// Generated by test/CMakeLists.txt: see test/test_paths.h.\nnamespace rdfl::test::paths {\n${RDFL_TEST_PATHS}}\n")
target_sources(rdfl_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.cc)

# Fuzzing (test/fuzz): the checked-in corpora replayed through each harness in this
# build, and — where clang is installed — a short libFuzzer run of each harness.
foreach(harness IN ITEMS pw_spec config matrix_market sweep_rows cli)
  add_executable(rdfl_fuzz_replay_${harness} fuzz/fuzz_${harness}.cc fuzz/replay_main.cc)
  add_test(NAME fuzz_corpus_${harness} COMMAND rdfl_fuzz_replay_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${harness})
  set_tests_properties(fuzz_corpus_${harness} PROPERTIES LABELS fuzz)
endforeach()
target_link_libraries(rdfl_fuzz_replay_pw_spec PRIVATE rdfl_core)
target_link_libraries(rdfl_fuzz_replay_config PRIVATE rdfl_cli)
target_link_libraries(rdfl_fuzz_replay_matrix_market PRIVATE rdfl_domains)
target_link_libraries(rdfl_fuzz_replay_sweep_rows PRIVATE rdfl_sweep rdfl_report)
target_link_libraries(rdfl_fuzz_replay_cli PRIVATE rdfl_cli)
find_program(RDFL_CLANGXX NAMES clang++ clang++-14)
set(RDFL_FUZZ_SECONDS 15 CACHE STRING "seconds each libFuzzer harness runs in the fuzz_short test")
if(RDFL_CLANGXX)
  add_test(NAME fuzz_short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.sh ${PROJECT_BINARY_DIR}/fuzz ${RDFL_FUZZ_SECONDS})
  # own_build: the harnesses are sanitized clang builds of their own, so the sanitized phase skips it.
  set_tests_properties(fuzz_short PROPERTIES LABELS "fuzz;own_build" TIMEOUT 900 ENVIRONMENT "RDFL_FUZZ_CXX=${RDFL_CLANGXX};RDFL_FUZZ_SEED=1")
else()
  message(STATUS "clang++ not found: the fuzz_short test (libFuzzer) is not registered; ./setup.sh installs clang")
endif()

# doctest_discover_tests cuts a TEST_CASE name at ';' (a CMake list separator): such a
# case would be registered under a name that matches nothing and pass without running.
# An unclosed '[' ("[0, 1)") is as bad: CMake does not split a list inside brackets, so the
# cases after it merge into one add_test that fails to register.
add_test(NAME test_names_have_no_semicolons
  COMMAND sh -c "! grep -rn --include=*.cc -e 'TEST_CASE(\"[^\"]*;' -e 'TEST_CASE(\"[^\"]*\\[[^]\"]*\"' ${CMAKE_CURRENT_SOURCE_DIR}")

# The oracle bound of docs/performance.md at a tiny size. The program checks that every
# count it reports is that of a real solution (true residual within 10x the tolerance)
# before printing anything, so the expected output appears only if the checks passed;
# an out-of-range flag must be refused with exit status 2 and a one-line message.
if(TARGET rdfl_reuse_bound)
  add_test(NAME reuse_bound_smoke COMMAND rdfl_reuse_bound --size 8 --pw-points 9 --max-dense 100)
  set_tests_properties(reuse_bound_smoke PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "recycle .* RDF/DF >= ")
  add_test(NAME reuse_bound_bad_flag COMMAND sh -c
    "out=$($<TARGET_FILE:rdfl_reuse_bound> --size 3 2>&1); test $? -eq 2 && test \"$out\" = '--size: must be in [4, 500] (got 3)'")
endif()

# Every command line of README.md and docs/ marked <!-- doc-test --> runs as printed, in a
# fresh folder with build/ pointing here (test/doc_commands.py). Needs Debian's python3.
find_program(RDFL_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(RDFL_SYSTEM_PYTHON3)
  add_test(NAME doc_commands
    COMMAND ${RDFL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(doc_commands PROPERTIES TIMEOUT 900 LABELS docs)
endif()

# Formatting: every C++ file as .clang-format prints it, no line over 110 columns
# (test/check_format.sh). Registered only where clang-format is installed (setup.sh does).
find_program(RDFL_CLANG_FORMAT NAMES clang-format clang-format-14)
if(RDFL_CLANG_FORMAT)
  add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR} ${RDFL_CLANG_FORMAT})
endif()
# Layering: every #include "…" of core, autodiff, solvers, domains, experiments and python
# points down the target graph (test/check_layering.py holds it; docs/architecture.md, "Targets").
if(RDFL_SYSTEM_PYTHON3)
  add_test(NAME layering COMMAND ${RDFL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
endif()
