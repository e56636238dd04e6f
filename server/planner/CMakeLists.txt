add_library(feint_planner STATIC
  Frontier.cpp
  MotionTree.cpp
  MotionTreeAnalysis.cpp
  MotionTreeCommit.cpp
  NodePool.cpp
  PlanBudget.cpp
  PlannerSettings.cpp
  PriorityTerms.cpp
  RocketIndex.cpp
  RocketSegments.cpp
)
add_library(feint::planner ALIAS feint_planner)
target_include_directories(feint_planner PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_planner PUBLIC feint::world feint::motion PRIVATE feint::warnings)
# No errno from sqrt (the planner never reads it): a square root is then one instruction, with
# the same value.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(feint_planner PRIVATE -fno-math-errno)
endif()
