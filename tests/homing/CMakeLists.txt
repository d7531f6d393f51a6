# Homing tests render their own views analytically (testing/circular_room.hpp).
file(GLOB MEANDER_HOMING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(homing_tests SOURCES ${MEANDER_HOMING_TESTS} LIBS meander::homing)
