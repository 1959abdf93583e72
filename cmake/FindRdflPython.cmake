# Finds what the Python module needs: a Python 3 interpreter with its development files
# and NumPy, and pybind11 (Debian: python3-dev python3-numpy pybind11-dev). Sets
# RDFL_PYTHON_FOUND; when something is missing, says what and builds without the module.
#
# The interpreter is pinned: machines often have another python3 first on PATH (a pyenv
# shim without NumPy) that FindPython3 would pick, and the module only imports into the
# interpreter it was built for. /usr/bin/python3 is the default; -DPython3_EXECUTABLE=...
# chooses another (a virtualenv's python, for instance).
set(RDFL_PYTHON_FOUND OFF)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the Python module is built and tested for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  # With Python3 already found, pybind11's config uses that interpreter (its "new" FindPython mode).
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(RDFL_PYTHON_FOUND ON)
  message(STATUS "Python module: building `import rdfl` for ${Python3_EXECUTABLE} "
                 "(Python ${Python3_VERSION}, NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")
else()
  message(STATUS "Python module: not built (needs Python 3 with development files and NumPy, and pybind11; "
                 "Debian: python3-dev python3-numpy pybind11-dev)")
endif()
