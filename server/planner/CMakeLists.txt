add_library(feint_planner STATIC
  MotionTree.cpp
  NodePool.cpp
  PlanBudget.cpp
  PlannerSettings.cpp
  PriorityTerms.cpp
)
add_library(feint::planner ALIAS feint_planner)
target_include_directories(feint_planner PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_planner PUBLIC feint::world feint::motion PRIVATE feint::warnings)
