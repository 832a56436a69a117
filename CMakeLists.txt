cmake_minimum_required(VERSION 3.25)
project(dcshape VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DCSHAPE_BUILD_TESTS "Build the tests" ON)
option(DCSHAPE_BUILD_BENCH "Build the benchmarks" ON)
option(DCSHAPE_BUILD_EXAMPLES "Build the numbered examples" ON)
option(DCSHAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DCSHAPE_FUZZ "Build only the libFuzzer targets (clang; see fuzz/ and the preset fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(DCSHAPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzzers are a build of their own: clang, the readers' sources only (no CGAL, no CHOLMOD),
# each compiled with libFuzzer's coverage and ASan + UBSan.
if(DCSHAPE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

include(GNUInstallDirs)

# Dependencies: Debian 12 packages only (scripts/install-deps.sh installs them).
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)  # libjpeg-turbo: the pictures `dcshape trace` reads (formats/picture.h)
find_package(ZLIB REQUIRED)  # the PNG writer deflates in parallel strips itself
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
# CHOLMOD (SuiteSparse 5): Debian ships no CMake config for it, so find the library directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# OpenCV's core and imgproc (Debian's libopencv-imgproc-dev, without the rest of OpenCV): the
# tracer's filters, pyramids and gradients (trace/). Debian ships OpenCV's CMake config only with
# the whole of libopencv-dev, so the two libraries are found directly.
find_path(OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
# CGAL 5 is header-only (meshing of the binding domain); Epick kernel, so GMP/MPFR only at link.
find_package(CGAL REQUIRED)

# The solver's and the blur's inner loops are SIMD over the four channels of a pixel. AVX2+FMA
# (x86-64-v3) roughly halves their instruction count; use it when the build machine has it (the
# README's commands build where they run). DCSHAPE_AVX2=OFF gives a baseline x86-64 binary.
set(_dcshape_host_avx2 OFF)
if(EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo _dcshape_cpuinfo LIMIT 65536)
  if(_dcshape_cpuinfo MATCHES " avx2 " AND _dcshape_cpuinfo MATCHES " fma ")
    set(_dcshape_host_avx2 ON)
  endif()
endif()
option(DCSHAPE_AVX2 "Compile with -mavx2 -mfma" ${_dcshape_host_avx2})
if(DCSHAPE_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # For every target alike: Eigen's alignment (and so its ABI) depends on these flags.
  add_compile_options(-mavx2 -mfma)
endif()

# Paths baked into tests and benchmarks.
set(DCSHAPE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
get_filename_component(DCSHAPE_SHARED_DATASETS "${CMAKE_CURRENT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)

# Video (dcshape animate -o OUT.mp4 / OUT.webm): FFmpeg's libraries from Debian (libavcodec with
# libx264 and libvpx, libavformat, libswscale).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

# ---------------------------------------------------------------------------------------------
# The core library: model and formats, render, mesh, weights, deform, edit. No UI.
file(GLOB_RECURSE DCSHAPE_CORE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/dcshape/*.cpp")
add_library(dcshape_core STATIC ${DCSHAPE_CORE_SOURCES})
add_library(dcshape::core ALIAS dcshape_core)
target_include_directories(dcshape_core PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>"
                                              "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_include_directories(dcshape_core SYSTEM PRIVATE "${CHOLMOD_INCLUDE_DIR}" "${OPENCV_INCLUDE_DIR}")
# nlohmann_json is public: model/rig.h keeps a rig file's unknown keys as JSON.
target_link_libraries(dcshape_core PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml PNG::PNG JPEG::JPEG ZLIB::ZLIB ${CHOLMOD_LIBRARY} CGAL::CGAL
          PkgConfig::LIBAV ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY})
target_compile_options(dcshape_core PRIVATE -Wall -Wextra -Wpedantic)
if(NOT DCSHAPE_SANITIZE)
  target_compile_options(dcshape_core PRIVATE $<$<CONFIG:Release>:-O3>)
endif()


# ---------------------------------------------------------------------------------------------
# Apps: thin layers over the core.
file(GLOB DCSHAPE_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/dcshape/*.cpp")
add_executable(dcshape ${DCSHAPE_CLI_SOURCES})
target_include_directories(dcshape PRIVATE "${CLI11_INCLUDE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/apps")
target_link_libraries(dcshape PRIVATE dcshape::core nlohmann_json::nlohmann_json)
target_compile_options(dcshape PRIVATE -Wall -Wextra)
# Every command includes command.h (CLI11 and nlohmann/json, header-only, their templates
# instantiated in every file): built as two unity files, 46 instead of 264 s of compiler time.
set_target_properties(dcshape PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
# `dcshape bench table1` measures the bundled examples of this source tree by default.
target_compile_definitions(dcshape PRIVATE DCSHAPE_DATA_DIR="${DCSHAPE_DATA_DIR}")

# The interactive editor: Dear ImGui (its GLFW and OpenGL 3 backends come with libimgui-dev),
# GLFW, OpenGL. Built when they are installed (scripts/install-deps.sh installs them).
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui stb)
  pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
endif()
find_package(OpenGL)
if(IMGUI_FOUND AND GLFW_FOUND AND OpenGL_FOUND)
  file(GLOB DCSHAPE_EDITOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/editor/*.cpp")
  add_executable(dcshape-editor ${DCSHAPE_EDITOR_SOURCES})
  target_include_directories(dcshape-editor PRIVATE "${CLI11_INCLUDE_DIR}")
  target_link_libraries(dcshape-editor PRIVATE dcshape::core PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})
  target_compile_options(dcshape-editor PRIVATE -Wall -Wextra)
  set(DCSHAPE_HAVE_EDITOR ON)
else()
  message(STATUS "dcshape-editor not built: libimgui-dev, libglfw3-dev or OpenGL missing")
endif()

# The Python module (python/, docs/python.md): on when Debian's python3-dev and pybind11-dev are
# installed; off under the sanitizers (an ASan module loads into python only with ASan preloaded).
if(NOT DCSHAPE_SANITIZE)
  include(python/find_python.cmake)
endif()
option(DCSHAPE_PYTHON "Build the Python module (python/)" ${DCSHAPE_PYTHON_AVAILABLE})
if(DCSHAPE_PYTHON AND DCSHAPE_SANITIZE)
  message(FATAL_ERROR "DCSHAPE_PYTHON cannot be combined with DCSHAPE_SANITIZE (see docs/python.md)")
endif()

# cmake --install and cpack -G DEB: the headers, the library with a CMake package config
# (find_package(dcshape) → dcshape::core), dcshape and dcshape-editor (cmake/install.cmake).
include(cmake/install.cmake)

if(DCSHAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DCSHAPE_PYTHON)
  add_subdirectory(python)
endif()
if(DCSHAPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DCSHAPE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
