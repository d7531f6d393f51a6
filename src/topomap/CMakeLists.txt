# Robot side: the topo-metric map and the landmark choice (paper §4.1, §8.2, §10.1).
meander_add_module(topomap
  SOURCES topo_metric_map.cpp landmark_selector.cpp
  PUBLIC_DEPS meander::localization meander::core)
