add_library(feint_lab STATIC
  Calibration.cpp
  CheckCommand.cpp
  ExperimentPoint.cpp
  ExperimentRun.cpp
  ExperimentSpec.cpp
  PointRunner.cpp
  Progress.cpp
  RunCommand.cpp
  RunTally.cpp
  Shooter.cpp
  Statistics.cpp)
add_library(feint::lab ALIAS feint_lab)
target_include_directories(feint_lab PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_lab PUBLIC feint::sim feint::world feint::motion feint::core
                                       CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
                                PRIVATE feint::warnings)
target_compile_definitions(feint_lab PRIVATE FEINT_SCENARIOS_DIR="${FEINT_SCENARIOS_DIR}")
feint_embed_text(feint_lab kExperimentSchema
                 ${PROJECT_SOURCE_DIR}/scenarios/experiments/experiment.schema.json)
