# `import rdfl`: the extension rdfl._rdfl (src/, pybind11) linked to librdfl.so, so that
# plugins loaded from Python share the engine's domain registry, and the pure-Python
# package rdfl/ around it. The build tree holds an importable package in
# build/python/rdfl/ (PYTHONPATH=build/python); `cmake --install` puts the same folder
# into RDFL_PYTHON_INSTALL_DIR (docs/python.md).
set(RDFL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/rdfl)

# NO_EXTRAS: no link-time optimisation (minutes of link time on 2 cores, nothing measurable to gain:
# the work is in librdfl.so).
pybind11_add_module(_rdfl MODULE NO_EXTRAS
  src/module.cc src/arrays.cc src/callable_model.cc src/errors.cc src/flags.cc src/json_to_python.cc
  src/malloc_priming.cc src/py_domain.cc src/py_methods.cc src/py_objective.cc src/stop_on_signal.cc
  src/tabular_domain.cc)
target_link_libraries(_rdfl PRIVATE rdfl_shared nlohmann_json::nlohmann_json Eigen3::Eigen)
set_target_properties(_rdfl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RDFL_PYTHON_PACKAGE_DIR}
  RDFL_ALLOW_UNDEFINED ON)  # no -z defs: libpython provides its symbols at import

# The pure-Python part is copied next to the extension at build time (not configure
# time), so an edit to rdfl/*.py is picked up by the next build.
file(GLOB RDFL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rdfl/*.py)
set(RDFL_PYTHON_COPIES)
foreach(source IN LISTS RDFL_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${RDFL_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${RDFL_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND RDFL_PYTHON_COPIES ${RDFL_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(rdfl_python_package ALL DEPENDS ${RDFL_PYTHON_COPIES})
add_dependencies(_rdfl rdfl_python_package)

# Installed into the interpreter's package folder under the install prefix (Debian:
# PREFIX/lib/python3.X/dist-packages, on sys.path for PREFIX = /usr/local); an absolute
# path (a virtualenv's site-packages) works too. The extension finds librdfl.so by a
# relative RPATH, so `cmake --install --prefix P` keeps working.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(_rdfl_site dist-packages)
else()
  set(_rdfl_site site-packages)
endif()
set(RDFL_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_rdfl_site}"
    CACHE PATH "where `cmake --install` puts the rdfl Python package (relative to the prefix, or absolute)")
if(IS_ABSOLUTE "${RDFL_PYTHON_INSTALL_DIR}")
  file(RELATIVE_PATH _rdfl_rpath ${RDFL_PYTHON_INSTALL_DIR}/rdfl ${CMAKE_INSTALL_FULL_LIBDIR})
else()
  file(RELATIVE_PATH _rdfl_rpath /prefix/${RDFL_PYTHON_INSTALL_DIR}/rdfl /prefix/${CMAKE_INSTALL_LIBDIR})
endif()
set_target_properties(_rdfl PROPERTIES INSTALL_RPATH "$ORIGIN/${_rdfl_rpath}")
install(TARGETS _rdfl LIBRARY DESTINATION ${RDFL_PYTHON_INSTALL_DIR}/rdfl)
install(FILES ${RDFL_PYTHON_SOURCES} DESTINATION ${RDFL_PYTHON_INSTALL_DIR}/rdfl)

if(RDFL_BUILD_TESTS AND RDFL_SANITIZE)
  # Under ASan/UBSan: the instrumented module in the uninstrumented interpreter, with the
  # ASan runtime preloaded (it must own malloc from the first allocation) and leak checks
  # off (CPython keeps objects alive at exit by design); PYTHONMALLOC=malloc so that
  # Python's own objects go through ASan too. The tests of bad input and of the array and
  # callable domains: the binding's own code paths (docs/python.md, "Sanitizers").
  # libstdc++ is preloaded too: python3 does not link it, and ASan's __cxa_throw interceptor
  # finds no real __cxa_throw unless libstdc++ is loaded when ASan starts (the first C++
  # exception then aborts with "CHECK failed: ... real___cxa_throw").
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE RDFL_ASAN_RUNTIME
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE RDFL_LIBSTDCXX
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_rdfl_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME python_asan
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${_rdfl_tests}/test_bad_input.py ${_rdfl_tests}/test_tabular.py
            ${_rdfl_tests}/test_callable_model.py)
  set_tests_properties(python_asan PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RDFL_BINARY=$<TARGET_FILE:rdfl>;PYTHONDONTWRITEBYTECODE=1;\
PYTHONMALLOC=malloc;LD_PRELOAD=${RDFL_ASAN_RUNTIME} ${RDFL_LIBSTDCXX};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;\
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
elseif(RDFL_BUILD_TESTS)
  # The Python tests, with the interpreter the module was built for and the build tree's
  # package first on the path; they call build/rdfl to compare with the CLI.
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(RDFL_PYTHON_TEST_ENV PYTHONPATH=${PROJECT_BINARY_DIR}/python RDFL_BINARY=$<TARGET_FILE:rdfl>
      RDFL_SOURCE_DIR=${PROJECT_SOURCE_DIR} RDFL_TEST_PLUGIN=$<TARGET_FILE:rdfl_plugin_windy_corridor>
      PYTHONDONTWRITEBYTECODE=1)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT "${RDFL_PYTHON_TEST_ENV}")
endif()
if(RDFL_BUILD_TESTS AND NOT RDFL_SANITIZE AND NOT IS_ABSOLUTE "${RDFL_PYTHON_INSTALL_DIR}")
  add_test(NAME python_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
            ${RDFL_PYTHON_INSTALL_DIR})
  set_tests_properties(python_install PROPERTIES TIMEOUT 120 LABELS python)
endif()
