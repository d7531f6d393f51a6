meander_add_benchmark(planner_bench SOURCES planner_bench.cpp LIBS meander::planner meander::occupancy)
