# World side: evaluation of runs against the truth (lane measures of paper §7; coverage, DESIGN.md §5)
# and the single-part experiment that wires the simulated robot to the robot-side meander part.
file(GLOB MEANDER_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(eval
  SOURCES ${MEANDER_EVAL_SOURCES}
  PUBLIC_DEPS meander::core meander::world meander::sim meander::meander meander::localization
              meander::topomap meander::control meander::occupancy meander::planner meander::io
              nlohmann_json::nlohmann_json Threads::Threads)
