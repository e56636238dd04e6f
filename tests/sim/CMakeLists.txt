feint_unit_tests(feint_sim_tests
  SOURCES
    WorkerPoolTest.cpp
  LIBS feint::sim feint::motion)
