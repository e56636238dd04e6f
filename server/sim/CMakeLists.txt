add_library(feint_sim STATIC AdaptiveBudget.cpp AvatarOverlaps.cpp CommandDirection.cpp CommitSchedule.cpp
  CrossingGroups.cpp DitherWatch.cpp PilotProbe.cpp ProgressWatch.cpp
  RoomScenario.cpp RouteFollower.cpp Simulation.cpp WorkerPool.cpp)
find_package(Threads REQUIRED)
add_library(feint::sim ALIAS feint_sim)
target_include_directories(feint_sim PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_sim PUBLIC feint::planner feint::world Threads::Threads PRIVATE feint::warnings)
feint_embed_text(feint_sim kRoomSchema ${PROJECT_SOURCE_DIR}/scenarios/rooms/room.schema.json)
target_link_libraries(feint_sim PUBLIC feint::core nlohmann_json::nlohmann_json)
