meander_add_benchmark(meander_part_bench SOURCES meander_part_bench.cpp LIBS meander::eval meander::world)
