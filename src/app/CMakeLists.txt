# The executable. Each command_<name>.cpp registers one subcommand (see commands.hpp).
file(GLOB MEANDER_APP_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command_*.cpp)
add_executable(meander main.cpp common_flags.cpp plan_argument.cpp dock_argument.cpp part_outputs.cpp ${MEANDER_APP_COMMANDS})
target_link_libraries(meander PRIVATE meander::core meander::io meander::world meander::homing meander::eval meander::planner meander::occupancy yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
set_target_properties(meander PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
meander_set_compile_options(meander)
