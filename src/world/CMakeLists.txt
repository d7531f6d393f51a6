# World side: floor plans (truth), ray casting, range sensors, panoramic renderer.
file(GLOB MEANDER_WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
meander_add_module(world
  SOURCES ${MEANDER_WORLD_SOURCES}
  PUBLIC_DEPS meander::core
  PRIVATE_DEPS meander::io yaml-cpp nlohmann_json::nlohmann_json meander::opencv)
