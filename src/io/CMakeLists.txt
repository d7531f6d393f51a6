meander_add_module(io
  SOURCES atomic_file.cpp config_loader.cpp image_io.cpp canvas.cpp
  PUBLIC_DEPS meander::core
  PRIVATE_DEPS yaml-cpp meander::opencv)
