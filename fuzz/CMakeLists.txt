# libFuzzer targets for the readers of untrusted files: CurveSetXML, SceneXML, rig JSON, replay JSON,
# animation JSON, authoring ops JSON, harry75369's .dvg, Vitelotte's .mvg, PNG and JPEG pictures.
#
# Configured on its own (the top-level CMakeLists returns after this file when DCSHAPE_FUZZ is
# ON): `cmake --preset fuzz`, or scripts/fuzz.sh, which also runs them. Only the sources the
# readers need are compiled, so no CGAL or CHOLMOD is needed and the build is short; libpng and
# libjpeg (Debian's, not instrumented) are linked into the picture target alone.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DCSHAPE_FUZZ needs clang (libFuzzer): configure with the preset 'fuzz' "
                      "or -DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-dev)")
endif()

find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

# Every object is instrumented for coverage and checked by ASan + UBSan; UB aborts (no recovery)
# so that libFuzzer records it as a crash.
set(DCSHAPE_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)

# What the readers and what the targets call after a successful read use: the document model
# and its geometry (the rig type among it) and the formats (the rig file among them); nothing of
# mesh/, weights/ or deform/, which need Eigen, CGAL and the binding.
set(_src "${PROJECT_SOURCE_DIR}/src/dcshape")
add_library(dcshape_fuzz_core STATIC
  "${_src}/model/cubic.cpp"
  "${_src}/model/document.cpp"
  "${_src}/model/junctions.cpp"
  "${_src}/model/path.cpp"
  "${_src}/model/rig.cpp"
  "${_src}/model/groups.cpp"
  "${_src}/model/selection.cpp"
  "${_src}/model/animation.cpp"
  "${_src}/model/path_ops.cpp"
  "${_src}/model/segment_split.cpp"
  "${_src}/util/text.cpp"
  "${_src}/formats/atomic_file.cpp"
  "${_src}/formats/curveset_xml.cpp"
  "${_src}/formats/document_io.cpp"
  "${_src}/formats/dvg.cpp"
  "${_src}/formats/foreign_text.cpp"
  "${_src}/formats/mvg.cpp"
  "${_src}/formats/junction_attributes.cpp"
  "${_src}/formats/scene_xml.cpp"
  "${_src}/formats/json_depth.cpp"
  "${_src}/formats/rig_json.cpp"
  "${_src}/formats/json_values.cpp"
  "${_src}/formats/animation_json.cpp"
  "${_src}/formats/ops_json.cpp"
  "${_src}/edit/replay.cpp")
target_include_directories(dcshape_fuzz_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(dcshape_fuzz_core PUBLIC pugixml::pugixml nlohmann_json::nlohmann_json
                                               Threads::Threads)
target_compile_options(dcshape_fuzz_core PRIVATE ${DCSHAPE_FUZZ_FLAGS} -Wall -Wextra)

foreach(target curveset_xml scene_xml rig replay animation ops dvg mvg)
  add_executable(fuzz_${target} "${target}_fuzz.cpp")
  target_link_libraries(fuzz_${target} PRIVATE dcshape_fuzz_core)
  target_include_directories(fuzz_${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE ${DCSHAPE_FUZZ_FLAGS} -Wall -Wextra)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# The picture reader on its own library: only fuzz_picture links libpng and libjpeg. (It reads
# files with formats/atomic_file.cpp, in dcshape_fuzz_core.)
add_library(dcshape_fuzz_picture STATIC "${_src}/formats/picture.cpp")
target_link_libraries(dcshape_fuzz_picture PUBLIC dcshape_fuzz_core PRIVATE PNG::PNG JPEG::JPEG)
target_compile_options(dcshape_fuzz_picture PRIVATE ${DCSHAPE_FUZZ_FLAGS} -Wall -Wextra)
# libpng's CRC and Adler-32 checks off (picture.cpp), so that mutations reach the pixels.
target_compile_definitions(dcshape_fuzz_picture PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
add_executable(fuzz_picture picture_fuzz.cpp)
target_link_libraries(fuzz_picture PRIVATE dcshape_fuzz_picture)
target_include_directories(fuzz_picture PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(fuzz_picture PRIVATE ${DCSHAPE_FUZZ_FLAGS} -Wall -Wextra)
target_link_options(fuzz_picture PRIVATE -fsanitize=fuzzer,address,undefined)
