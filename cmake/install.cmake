# Installing dcshape: `cmake --install build/release [--prefix DIR]` and `cpack -G DEB`.
#
# Puts in place the library's headers (include/dcshape/...), libdcshape_core.a, the CMake
# package (lib/cmake/dcshape: find_package(dcshape) gives dcshape::core), the dcshape and
# dcshape-editor programs, and the Python package (lib/python3/dist-packages/dcshape, when built). The package config finds the Debian packages the library links with
# (cmake/dcshapeConfig.cmake.in), so a consumer needs their -dev packages, which the .deb
# depends on. tests/package/install_test.sh builds examples/ against an installed copy.
include(CMakePackageConfigHelpers)

set_target_properties(dcshape_core PROPERTIES EXPORT_NAME core)
# Eigen's memory layout (so the ABI of every type holding an Eigen matrix) depends on the
# vector flags: a consumer compiles with the ones the library was built with.
if(DCSHAPE_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(dcshape_core INTERFACE -mavx2 -mfma)
endif()

install(TARGETS dcshape_core EXPORT dcshapeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/src/dcshape" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(TARGETS dcshape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET dcshape-editor)
  install(TARGETS dcshape-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(DCSHAPE_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/dcshape")
install(EXPORT dcshapeTargets NAMESPACE dcshape:: DESTINATION "${DCSHAPE_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dcshapeConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/dcshapeConfig.cmake" INSTALL_DESTINATION "${DCSHAPE_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dcshapeConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dcshapeConfig.cmake" "${PROJECT_BINARY_DIR}/dcshapeConfigVersion.cmake"
        DESTINATION "${DCSHAPE_CMAKE_DIR}")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# cpack -G DEB (run in the build folder): one package, dcshape_<version>_<arch>.deb. Its
# dependencies are Debian's: the runtime libraries the programs load (found by dpkg-shlibdeps)
# and the -dev packages a find_package(dcshape) consumer compiles and links with.
set(CPACK_PACKAGE_NAME dcshape)
set(CPACK_PACKAGE_VENDOR "dcshape")
set(CPACK_PACKAGE_CONTACT "dcshape developers <dcshape@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Reshape diffusion curve images: library, command-line tool and editor")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.4), libsuitesparse-dev, libcgal-dev, libgmp-dev, libmpfr-dev, libboost-dev, libpugixml-dev, libpng-dev, libjpeg-dev, libopencv-imgproc-dev, zlib1g-dev, nlohmann-json3-dev, libavcodec-dev, libavformat-dev, libswscale-dev, pkg-config")
# The Python module (python/CMakeLists.txt installs it) is for the python3 it was built with.
if(DCSHAPE_PYTHON)
  math(EXPR _dcshape_py_next "${Python3_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_dcshape_py_next}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "dcshape reads, renders and reshapes diffusion curve images (Orzan et al. 2008) by bounded\n biharmonic weights, with local edits, keyframe animation and authoring. The package holds the\n C++ library (headers, static library, CMake package dcshape::core), the dcshape command-line\n tool and the dcshape-editor interactive editor.")
include(CPack)
