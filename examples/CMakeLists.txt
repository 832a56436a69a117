# Numbered examples: small programs over the library. They build with everything else and
# CTest runs each on the bundled data, so they cannot rot.
#
# This folder is also a project of its own over an installed dcshape (what another project
# does; tests/package/install_test.sh checks it):
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/where/dcshape/is/installed
#   cmake --build build/examples
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(dcshape_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(dcshape 0.1 REQUIRED)
endif()
foreach(example 01_info 02_render 03_local_edit 04_deform)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE dcshape::core)
endforeach()
if(DCSHAPE_BUILD_TESTS)
  add_test(NAME example_01_info COMMAND 01_info "${DCSHAPE_DATA_DIR}/examples/poivron.xml")
  add_test(NAME example_02_render COMMAND 02_render "${DCSHAPE_DATA_DIR}/examples/lady_bug.xml"
           "${CMAKE_CURRENT_BINARY_DIR}/02_render.png")
  add_test(NAME example_03_local_edit COMMAND 03_local_edit "${DCSHAPE_DATA_DIR}/examples/poivron.xml")
  add_test(NAME example_04_deform COMMAND 04_deform "${DCSHAPE_DATA_DIR}/examples/poivron.xml"
           "${CMAKE_CURRENT_BINARY_DIR}/04_deform.xml")
endif()
