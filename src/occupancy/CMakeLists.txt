# Robot side: the range-sensor obstacle map (OctoMap), its 2-D view, the port's coverage, map files.
file(GLOB MEANDER_OCCUPANCY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(occupancy
  SOURCES ${MEANDER_OCCUPANCY_SOURCES}
  PUBLIC_DEPS meander::core
  PRIVATE_DEPS meander::io meander::octomap)
