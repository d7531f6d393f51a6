file(GLOB MEANDER_WORLD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(world_tests SOURCES ${MEANDER_WORLD_TESTS} LIBS meander::world meander::io)
