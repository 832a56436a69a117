# Numbered examples: small programs over the library; built in CI so they cannot rot, and run
# by the tests (tests/examples) on the bundled data.
foreach(example 01_info 02_render)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE dcshape::core)
endforeach()
