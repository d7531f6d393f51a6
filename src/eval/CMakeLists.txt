# World side: evaluation of runs against the truth (lane measures of paper §7; coverage, DESIGN.md §5).
file(GLOB MEANDER_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(eval
  SOURCES ${MEANDER_EVAL_SOURCES}
  PUBLIC_DEPS meander::core)
