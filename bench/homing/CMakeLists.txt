# Speed of min-warping (docs/BENCHMARKS.md): table building and search separately.
meander_add_benchmark(min_warp_bench SOURCES min_warp_bench.cpp LIBS meander::homing)
target_include_directories(min_warp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/homing)

# Accuracy against the true geometry on rendered views (docs/RESULTS.md): an experiment program,
# not a Google Benchmark; world side (renderer, floor plans) and homing meet only here.
add_executable(min_warp_accuracy min_warp_accuracy.cpp)
target_link_libraries(min_warp_accuracy PRIVATE meander::homing meander::world meander::io CLI11::CLI11)
meander_set_compile_options(min_warp_accuracy)
