# ctest labels from doctest test suites (issue 28: which tests run in which CI phase is
# decided where each test is registered, by `TEST_CASE("…" * doctest::test_suite("L"))`,
# not by a hand-kept regex).
#
# rdfl_doctest_suite_labels(TARGET SUITES s1 s2 …) appends to the directory's ctest
# include files a script, written after every build of TARGET, that gives every test case
# of doctest suite `s` the ctest label `s`. It must come after doctest_discover_tests(TARGET),
# whose script sets the tests' (empty) labels first. A suite the binary uses that is not in
# SUITES fails the build, so a misspelt label can never put a test into no phase.
function(rdfl_doctest_suite_labels target)
  cmake_parse_arguments(ARG "" "" "SUITES" ${ARGN})
  set(ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suite_labels.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -D "TEST_EXECUTABLE=$<TARGET_FILE:${target}>"
            -D "SUITES=${ARG_SUITES}" -D "CTEST_FILE=${ctest_file}"
            -P "${PROJECT_SOURCE_DIR}/cmake/DoctestSuiteLabelsScript.cmake"
    VERBATIM)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${ctest_file}")
endfunction()
