# The synthetic motion library and fixture, shared with the world benchmark.
add_library(feint_world_test_support STATIC SyntheticLibrary.cpp)
target_include_directories(feint_world_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(feint_world_test_support PUBLIC feint::world feint::motion
                                               PRIVATE feint::warnings)

feint_unit_tests(feint_world_tests
  SOURCES
    AvatarCollisionTest.cpp
    AvatarForecastTest.cpp
    AvatarGridTest.cpp
    BoxGridTest.cpp
    ClipVolumesTest.cpp
    MotionLogRecorderTest.cpp
    MovingObjectTest.cpp
    RocketLauncherTest.cpp
    RocketTest.cpp
    SceneErrorsTest.cpp
    SceneSizingTest.cpp
    SceneTest.cpp
    SceneVariantTest.cpp
    SegmentHitsBoxTest.cpp
    WorldTest.cpp
  LIBS feint_world_test_support feint::world)
