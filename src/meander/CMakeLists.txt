# Robot side: one meander part (paper §4.1). Never links world/sim/eval.
file(GLOB MEANDER_MEANDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(meander
  SOURCES ${MEANDER_MEANDER_SOURCES}
  PUBLIC_DEPS meander::control meander::localization meander::topomap meander::core)
