# Benchmarks (Google Benchmark). Not registered with ctest: they measure, they do not pass or
# fail. Run them from a Release build, e.g. ./tests/bench/bench_nearest_node.
find_package(benchmark REQUIRED)

# sg_add_benchmark(name sources... LIBS libs...) : one benchmark executable.
function(sg_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

sg_add_benchmark(bench_nearest_node bench_nearest_node.cpp LIBS sensegraph_core)
sg_add_benchmark(bench_simulation bench_simulation.cpp LIBS sensegraph_core)
target_compile_definitions(bench_simulation PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sg_add_benchmark(bench_render bench_render.cpp LIBS sensegraph_render)
target_compile_definitions(bench_render PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sg_add_benchmark(bench_gui_frame bench_gui_frame.cpp LIBS sensegraph_gui)
target_compile_definitions(bench_gui_frame PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sg_add_benchmark(bench_robot_loading bench_robot_loading.cpp LIBS sensegraph_core)
