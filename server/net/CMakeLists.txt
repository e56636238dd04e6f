find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
add_library(feint_asio INTERFACE)
target_include_directories(feint_asio SYSTEM INTERFACE ${ASIO_INCLUDE_DIR})
target_compile_definitions(feint_asio INTERFACE ASIO_STANDALONE)

add_library(feint_net STATIC
  AgonesSdk.cpp
  LatencyHistogram.cpp
  Metrics.cpp
  RecordFile.cpp
  Room.cpp
  RoomGame.cpp
  RoomStream.cpp
  SampledPoses.cpp
  Interest.cpp
  Stream.cpp
  Server.cpp
  ServerConfig.cpp
  SlowConsumer.cpp
  Subscriptions.cpp
  TreeMessage.cpp
  StaticFiles.cpp
)
add_library(feint::net ALIAS feint_net)
target_include_directories(feint_net PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_net
  PUBLIC feint::sim feint::protocol
  PRIVATE feint_asio websocketpp::websocketpp prometheus-cpp::core spdlog::spdlog CLI11::CLI11
          nlohmann_json::nlohmann_json feint::warnings)
