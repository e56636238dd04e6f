feint_unit_tests(feint_sim_tests
  SOURCES
    AdaptiveBudgetTest.cpp
    AvatarOverlapsTest.cpp
    AvoidAvatarsTest.cpp
    CommandDirectionTest.cpp
    CommitScheduleTest.cpp
    CrowdTest.cpp
    DitherWatchTest.cpp
    DodgeTest.cpp
    PilotReversalTest.cpp
    PlanBudgetSettingsTest.cpp
    RoomScenarioTest.cpp
    RouteFollowerTest.cpp
    SceneTraversalTest.cpp
    SimulationTest.cpp
    WorkerPoolTest.cpp
  LIBS feint::sim feint::motion)
