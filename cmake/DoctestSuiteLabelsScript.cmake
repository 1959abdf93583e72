cmake_minimum_required(VERSION 3.20)  # policies for `cmake -P` (IN_LIST)
# Run by rdfl_doctest_suite_labels (DoctestSuiteLabels.cmake) after a build:
#   cmake -D TEST_EXECUTABLE=… -D SUITES=a;b -D CTEST_FILE=… -P DoctestSuiteLabelsScript.cmake
# Writes CTEST_FILE: one set_tests_properties(… LABELS s) per test case of each suite s.

# The lines doctest prints between its banners ("[doctest] …" and "====…" are not names).
function(doctest_listing out_var)
  execute_process(COMMAND "${TEST_EXECUTABLE}" ${ARGN} OUTPUT_VARIABLE output RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "'${TEST_EXECUTABLE} ${ARGN}' failed (${result}):\n${output}")
  endif()
  string(REPLACE ";" "\\;" output "${output}")
  string(REPLACE "\n" ";" lines "${output}")
  set(names)
  foreach(line IN LISTS lines)
    if(line STREQUAL "" OR line MATCHES "^\\[doctest\\] " OR line MATCHES "^=+$")
      continue()
    endif()
    list(APPEND names "${line}")
  endforeach()
  set(${out_var} "${names}" PARENT_SCOPE)
endfunction()

doctest_listing(used --list-test-suites)
foreach(suite IN LISTS used)
  if(NOT suite IN_LIST SUITES)
    message(FATAL_ERROR "${TEST_EXECUTABLE}: doctest test suite '${suite}' is not a known ctest label "
                        "(known: ${SUITES}; test/CMakeLists.txt, docs/reliability.md)")
  endif()
endforeach()

set(script "")
foreach(suite IN LISTS SUITES)
  doctest_listing(cases --list-test-cases "--test-suite=${suite}")
  foreach(name IN LISTS cases)
    string(APPEND script "set_tests_properties([==[${name}]==] PROPERTIES LABELS ${suite})\n")
  endforeach()
endforeach()
file(WRITE "${CTEST_FILE}" "${script}")
