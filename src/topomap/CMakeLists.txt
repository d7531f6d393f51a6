# Robot side: the topo-metric map, the landmark choice (paper §4.1, §8.2, §10.1) and the map as a
# pose graph (issue 37, Ceres).
meander_add_module(topomap
  SOURCES topo_metric_map.cpp landmark_selector.cpp pose_graph.cpp
  PUBLIC_DEPS meander::localization meander::core
  PRIVATE_DEPS Ceres::ceres)
