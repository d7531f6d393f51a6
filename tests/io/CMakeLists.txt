meander_add_test(io_tests
  SOURCES config_loader_test.cpp image_io_test.cpp
  LIBS meander::io)
