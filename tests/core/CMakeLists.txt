meander_add_test(core_tests
  SOURCES angles_test.cpp pose2_test.cpp random_test.cpp
  LIBS meander::core)
