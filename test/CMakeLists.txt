find_package(doctest REQUIRED)
include(doctest)

# One test binary; doctest_discover_tests registers each TEST_CASE with ctest.
add_executable(rdfl_tests
  test_main.cc
  test_util.cc
  backward_induction_test.cc
  cancer_test.cc
  cli_test.cc
  domain_gradients_test.cc
  methods_test.cc
  mountain_car_test.cc
  parse_test.cc
  planner_test.cc
  policy_evaluation_test.cc
  pw_spec_test.cc
  scalar_agreement_test.cc
  seeding_test.cc
  sweep_test.cc
  toy_domain_test.cc)
target_link_libraries(rdfl_tests PRIVATE rdfl_cli doctest::doctest)
target_compile_definitions(rdfl_tests PRIVATE RDFL_BINARY="$<TARGET_FILE:rdfl>")
add_dependencies(rdfl_tests rdfl)
doctest_discover_tests(rdfl_tests)
