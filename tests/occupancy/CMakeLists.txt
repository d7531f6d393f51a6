file(GLOB MEANDER_OCCUPANCY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(occupancy_tests SOURCES ${MEANDER_OCCUPANCY_TESTS} LIBS meander::occupancy meander::io)
