# Homing tests render their own views analytically (testing/circular_room.hpp) and with the
# world renderer (tests may use the world side; the homing library never does).
file(GLOB MEANDER_HOMING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
meander_add_test(homing_tests SOURCES ${MEANDER_HOMING_TESTS} LIBS meander::homing meander::world)
