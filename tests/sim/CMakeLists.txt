file(GLOB MEANDER_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(sim_tests SOURCES ${MEANDER_SIM_TESTS} LIBS meander::sim meander::world)
