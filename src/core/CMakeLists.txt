meander_add_module(core
  SOURCES angles.cpp random.cpp progress.cpp
  PUBLIC_DEPS Eigen3::Eigen)
