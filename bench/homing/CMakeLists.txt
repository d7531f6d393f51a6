# Speed of min-warping (docs/BENCHMARKS.md): table building and search separately.
meander_add_benchmark(min_warp_bench SOURCES min_warp_bench.cpp LIBS meander::homing)
target_include_directories(min_warp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/homing)
