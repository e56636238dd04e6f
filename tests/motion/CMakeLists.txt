feint_unit_tests(feint_motion_tests
  SOURCES
    PlacementTest.cpp
  LIBS feint::motion)
