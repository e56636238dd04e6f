feint_unit_tests(feint_sim_tests
  SOURCES
    AdaptiveBudgetTest.cpp
    CommandDirectionTest.cpp
    CommitScheduleTest.cpp
    CrowdTest.cpp
    DodgeTest.cpp
    PilotReversalTest.cpp
    PlanBudgetSettingsTest.cpp
    RoomScenarioTest.cpp
    SceneTraversalTest.cpp
    WorkerPoolTest.cpp
  LIBS feint::sim feint::motion)
