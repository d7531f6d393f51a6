# Robot side, upper layer (paper §10.1): transit paths (OMPL), the next part's candidates and
# their objective, a path follower. Never includes world/sim/eval headers.
file(GLOB MEANDER_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(planner
  SOURCES ${MEANDER_PLANNER_SOURCES}
  PUBLIC_DEPS meander::core meander::occupancy meander::control meander::meander meander::localization
              meander::topomap meander::homing
  PRIVATE_DEPS meander::ompl)
