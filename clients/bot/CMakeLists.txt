# feint-bot: the command-line client. Its pieces are a library so that tests/clients/ can test
# them; the program is BotMain.cpp.
add_library(feint_bot STATIC
  AvatarMirror.cpp
  BotConnection.cpp
  BotMode.cpp
  BotReport.cpp
  BotRunner.cpp
  ClockSync.cpp
  ConnectionStats.cpp
  HttpGet.cpp
  PilotRoute.cpp
  RandomRocketModel.cpp
  RoleMix.cpp
  SampleSet.cpp
  SceneObstacles.cpp
  ServerUrl.cpp
  SharedData.cpp
  WilsonInterval.cpp
)
add_library(feint::bot ALIAS feint_bot)
# Headers are included as "bot/...".
target_include_directories(feint_bot PUBLIC ${PROJECT_SOURCE_DIR}/clients)
target_link_libraries(feint_bot
  PUBLIC feint::protocol feint::motion feint::core feint_asio websocketpp::websocketpp
         nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE feint::warnings)
feint_embed_text(feint_bot kBotSceneSchema ${PROJECT_SOURCE_DIR}/scenarios/scenes/scene.schema.json)

add_executable(feint-bot BotMain.cpp)
target_link_libraries(feint-bot PRIVATE feint::bot CLI11::CLI11 feint::warnings)
