# feint-lab: data checks and experiments.
add_executable(feint-lab LabMain.cpp)
target_link_libraries(feint-lab PRIVATE feint::lab feint::warnings)

# feint-motion: synthesize, inspect and import motion libraries.
add_executable(feint-motion MotionMain.cpp MotionGraphCommand.cpp MotionImportCommand.cpp
                            MotionMocapCommand.cpp
                            MotionPoseVectorsCommand.cpp MotionQualityCommand.cpp)
target_link_libraries(feint-motion PRIVATE feint::motion CLI11::CLI11 nlohmann_json::nlohmann_json
                                           feint::warnings)
target_compile_definitions(feint-motion PRIVATE FEINT_SCENARIOS_DIR="${FEINT_SCENARIOS_DIR}")

# feint-server: the authoritative server.
add_executable(feint-server ServerMain.cpp)
target_link_libraries(feint-server PRIVATE feint::net CLI11::CLI11 spdlog::spdlog
                                           nlohmann_json::nlohmann_json feint::warnings)
target_compile_definitions(feint-server PRIVATE FEINT_SCENARIOS_DIR="${FEINT_SCENARIOS_DIR}"
                                                FEINT_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
                                                FEINT_PROTOCOL_JS_DIR="${PROJECT_SOURCE_DIR}/protocol/js")
