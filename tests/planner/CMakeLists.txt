file(GLOB MEANDER_PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(planner_tests SOURCES ${MEANDER_PLANNER_TESTS} LIBS meander::planner meander::occupancy meander::sim meander::world)
target_include_directories(planner_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
