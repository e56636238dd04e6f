feint_unit_tests(feint_planner_tests
  SOURCES
    FrontierTest.cpp
    MotionTreeTest.cpp
    NodePoolTest.cpp
    PriorityTermsTest.cpp
    RocketIndexTest.cpp
    RocketSegmentsTest.cpp
  LIBS feint::planner)
