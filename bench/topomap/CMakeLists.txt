meander_add_benchmark(pose_graph_bench SOURCES pose_graph_bench.cpp LIBS meander::topomap)
