# feint-motion: synthesize, inspect and import motion libraries.
add_executable(feint-motion MotionMain.cpp MotionImportCommand.cpp)
target_link_libraries(feint-motion PRIVATE feint::motion CLI11::CLI11 nlohmann_json::nlohmann_json
                                           feint::warnings)
target_compile_definitions(feint-motion PRIVATE FEINT_SCENARIOS_DIR="${FEINT_SCENARIOS_DIR}")
