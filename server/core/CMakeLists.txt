add_library(feint_core STATIC JsonSchema.cpp RandomRockets.cpp)
add_library(feint::core ALIAS feint_core)
target_include_directories(feint_core PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_core PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE valijson feint::warnings)
