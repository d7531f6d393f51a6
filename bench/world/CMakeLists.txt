# Speed of the simulated sensors (docs/BENCHMARKS.md, section "World").
meander_add_benchmark(world_bench SOURCES render_bench.cpp LIBS meander::world)
