feint_unit_tests(feint_motion_tests
  SOURCES
    BvhImporterTest.cpp
    BvhParserTest.cpp
    ClipAnalysisTest.cpp
    ClipWarpTest.cpp
    DefaultLibraryTest.cpp
    MocapWalkTest.cpp
    MotionGraphTest.cpp
    MotionLibraryFileTest.cpp
    MotionLogTest.cpp
    MotionQualityTest.cpp
    SegmentPlaybackTest.cpp
    StopPathsTest.cpp
    PlacementTest.cpp
    PoseVectorsTest.cpp
    TransitionTest.cpp
  LIBS feint::motion)
