# Benchmark programs: each prints its figures beside a baseline measured in the same run.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE dcshape::core)
target_compile_definitions(render_bench PRIVATE DCSHAPE_DATA_DIR="${DCSHAPE_DATA_DIR}")
add_executable(bind_bench bind_bench.cpp)
target_link_libraries(bind_bench PRIVATE dcshape::core)
target_compile_definitions(bind_bench PRIVATE DCSHAPE_DATA_DIR="${DCSHAPE_DATA_DIR}")
