feint_unit_tests(feint_planner_tests
  SOURCES
    MotionTreeTest.cpp
    PriorityTermsTest.cpp
  LIBS feint::planner)
