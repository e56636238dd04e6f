# The wire protocol's C++ codec: plain message structs, JSON text encode/decode with
# validation, and the binary sampled-pose frames. Depends only on nlohmann-json and GLM.
add_library(feint_protocol STATIC
  cpp/src/ContinuationCodec.cpp
  cpp/src/JsonCodec.cpp
  cpp/src/PoseCodec.cpp
  cpp/src/PoseStreamCodec.cpp
  cpp/src/ProtocolVersion.cpp
  cpp/src/RocketCodec.cpp)
add_library(feint::protocol ALIAS feint_protocol)
# Public headers are included as "protocol/...".
target_include_directories(feint_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_link_libraries(feint_protocol
  PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE feint::warnings)
