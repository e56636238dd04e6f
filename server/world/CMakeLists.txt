add_library(feint_world STATIC
  AvatarCollision.cpp
  AvatarForecast.cpp
  AvatarGrid.cpp
  BoxGrid.cpp
  ClipVolumes.cpp
  Command.cpp
  Goal.cpp
  MotionLogRecorder.cpp
  MovingObject.cpp
  NearbyObstacles.cpp
  OrientedBox.cpp
  RocketLauncher.cpp
  Route.cpp
  Scene.cpp
  SceneFile.cpp
  SceneVariant.cpp
  Shooter.cpp
  World.cpp
  WorldEvent.cpp
)
add_library(feint::world ALIAS feint_world)
target_include_directories(feint_world PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_world PUBLIC feint::motion feint::core glm::glm
                                  nlohmann_json::nlohmann_json PRIVATE feint::warnings)
feint_embed_text(feint_world kSceneSchema ${PROJECT_SOURCE_DIR}/scenarios/scenes/scene.schema.json)
