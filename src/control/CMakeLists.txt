# Robot side: the lane controller, lane-switch controller and turn on the spot (paper §4.2).
file(GLOB MEANDER_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(control
  SOURCES ${MEANDER_CONTROL_SOURCES}
  PUBLIC_DEPS meander::core)
