meander_add_benchmark(planner_bench SOURCES planner_bench.cpp LIBS meander::planner meander::occupancy)
meander_add_benchmark(coverage_plan_bench SOURCES coverage_plan_bench.cpp LIBS meander::planner meander::occupancy)
