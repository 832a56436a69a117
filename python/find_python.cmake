# Finds what the Python module needs (Python 3's interpreter and headers, pybind11's CMake
# config) and sets DCSHAPE_PYTHON_AVAILABLE. Debian's python3 comes first: python3-numpy,
# python3-pybind11 and python3-pytest are packages for it (a pyenv or venv python3 earlier on
# PATH usually has none of them); -DPython3_EXECUTABLE=... picks another.
set(DCSHAPE_PYTHON_AVAILABLE OFF)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(DCSHAPE_PYTHON_AVAILABLE ON)
  endif()
endif()
if(NOT DCSHAPE_PYTHON_AVAILABLE)
  message(STATUS "dcshape Python module not built: python3-dev or pybind11-dev missing")
endif()
