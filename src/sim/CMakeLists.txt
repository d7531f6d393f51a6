# World side: the simulated robot body (true motion, noise, collisions, clock, camera log) and
# the homing noise model of paper §5.4.
file(GLOB MEANDER_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(sim
  SOURCES ${MEANDER_SIM_SOURCES}
  PUBLIC_DEPS meander::core meander::world)
