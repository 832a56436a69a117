find_package(GTest REQUIRED)
include(GoogleTest)

# The serial rasterizer reference must round exactly as the -O3 library does: compiled on its
# own (no precompiled header, not in a unity file) with the library's optimization.
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/render/serial_curve_raster_reference.cpp"
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>" SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)

# One test executable per pipeline folder; tests/<part>/x_test.cpp mirrors src/dcshape/<part>/x.cpp.
file(GLOB DCSHAPE_TEST_PARTS LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(part ${DCSHAPE_TEST_PARTS})
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${part}" AND NOT part STREQUAL "common")
    file(GLOB part_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp")
    if(part_sources)
      set(target "test_${part}")
      add_executable(${target} ${part_sources})
      target_link_libraries(${target} PRIVATE dcshape::core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                                              PkgConfig::LIBAV)
      target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
      target_compile_definitions(${target} PRIVATE
        DCSHAPE_DATA_DIR="${DCSHAPE_DATA_DIR}"
        DCSHAPE_SHARED_DATASETS="${DCSHAPE_SHARED_DATASETS}"
        DCSHAPE_CLI_PATH="$<TARGET_FILE:dcshape>")
      add_dependencies(${target} dcshape)
      target_compile_definitions(${target} PRIVATE DCSHAPE_TEST_REPLAYS="${CMAKE_CURRENT_SOURCE_DIR}/editor_replays"
        DCSHAPE_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
      if(TARGET dcshape-editor)
        target_compile_definitions(${target} PRIVATE DCSHAPE_EDITOR_PATH="$<TARGET_FILE:dcshape-editor>")
        add_dependencies(${target} dcshape-editor)
      endif()
      # Build time (most of CI's): the test code itself is compiled at -O1 in Release (the
      # library under test keeps its own -O3), and every test target shares one precompiled
      # header of the heavy headers they all include (the first target builds it).
      # GCC 12 warns, wrongly, of a memcpy overflow in std::string's operator+ at -O1 (GCC PR
      # 105329).
      target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1> -Wno-stringop-overflow)
      if(NOT DCSHAPE_TEST_PCH_TARGET)
        set(DCSHAPE_TEST_PCH_TARGET ${target})
        target_precompile_headers(${target} PRIVATE
          <gtest/gtest.h> <Eigen/Core> <Eigen/SparseCore> <nlohmann/json.hpp>
          <algorithm> <cmath> <filesystem> <fstream> <functional> <random> <string> <vector>)
      else()
        target_precompile_headers(${target} REUSE_FROM ${DCSHAPE_TEST_PCH_TARGET})
      endif()
      # …and each target's files are compiled four at a time as one (unity build). The three
      # together: 508 → 179 s of compiler time for the Release tests. Helpers in different
      # test files of a folder therefore need different names.
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()

# The layers of src/dcshape (model < formats < mesh < weights < deform < edit): no file includes
# from a folder above its own (tests/layering.cmake lists what each folder may include).
add_test(NAME SourceLayering
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src/dcshape" -P
                 "${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake")

# The installed package as another project uses it (cmake --install, find_package(dcshape),
# cpack -G DEB). Not under the sanitizers: an installed library carries no -fsanitize link flags.
if(NOT DCSHAPE_SANITIZE)
  add_test(NAME PackageInstall
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(PackageInstall PROPERTIES TIMEOUT 900)
endif()
