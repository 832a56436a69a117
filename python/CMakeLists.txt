# The Python module dcshape (docs/python.md): _dcshape (pybind11) and the package around it,
# assembled in <build>/python/dcshape so that PYTHONPATH=<build>/python imports it; its tests
# (pytest, python/tests) are the ctest PythonTests.

# Everything the core library holds goes into a shared object.
# -fno-semantic-interposition: the library is linked statically, so its functions may still be
# inlined and called directly as without -fPIC (GCC otherwise assumes they can be interposed).
set_target_properties(dcshape_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_property(TARGET dcshape_core APPEND PROPERTY COMPILE_OPTIONS -fno-semantic-interposition)

set(DCSHAPE_PY_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/dcshape")
file(GLOB DCSHAPE_PY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# NO_EXTRAS: no link-time optimization of the module (its hot loops are the library's, -O3
# already); on the 2-core machine an LTO link costs more than it returns.
pybind11_add_module(_dcshape MODULE NO_EXTRAS ${DCSHAPE_PY_SOURCES})
target_link_libraries(_dcshape PRIVATE dcshape::core nlohmann_json::nlohmann_json)
target_compile_options(_dcshape PRIVATE -Wall -Wextra)
set_target_properties(_dcshape PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${DCSHAPE_PY_PACKAGE_DIR}")
if(NOT CMAKE_BUILD_TYPE MATCHES "Debug|RelWithDebInfo")
  pybind11_strip(_dcshape)
endif()

# The pure-Python part of the package, copied beside the module whenever it changes.
set(DCSHAPE_PY_COPIES "")
foreach(f __init__.py __init__.pyi py.typed)
  add_custom_command(OUTPUT "${DCSHAPE_PY_PACKAGE_DIR}/${f}"
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/dcshape/${f}" "${DCSHAPE_PY_PACKAGE_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dcshape/${f}")
  list(APPEND DCSHAPE_PY_COPIES "${DCSHAPE_PY_PACKAGE_DIR}/${f}")
endforeach()
add_custom_target(dcshape_python_package ALL DEPENDS ${DCSHAPE_PY_COPIES})
add_dependencies(_dcshape dcshape_python_package)

if(DCSHAPE_BUILD_TESTS)
  # The suite compares with the command-line tool: build it with the module.
  add_dependencies(_dcshape dcshape)
  add_test(NAME PythonTests
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(PythonTests PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DCSHAPE_BUILD_DIR=${PROJECT_BINARY_DIR};DCSHAPE_CLI=$<TARGET_FILE:dcshape>;DCSHAPE_DATA_DIR=${DCSHAPE_DATA_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_WAIT_POLICY=passive")
endif()

# Installed where Debian's python3 looks (/usr/lib/python3/dist-packages with the .deb's /usr
# prefix; PYTHONPATH=<prefix>/lib/python3/dist-packages for another prefix).
set(DCSHAPE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the dcshape Python package, relative to the prefix")
install(TARGETS _dcshape LIBRARY DESTINATION "${DCSHAPE_PYTHON_INSTALL_DIR}/dcshape")
install(FILES dcshape/__init__.py dcshape/__init__.pyi dcshape/py.typed
        DESTINATION "${DCSHAPE_PYTHON_INSTALL_DIR}/dcshape")
