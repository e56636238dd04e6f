add_library(feint_lab STATIC
  Calibration.cpp
  CheckCommand.cpp
  ExperimentPoint.cpp
  ExperimentRun.cpp
  ExperimentSpec.cpp
  PointRunner.cpp
  Progress.cpp
  RunCommand.cpp
  RunRecord.cpp
  RunTally.cpp
  Statistics.cpp
  VariantCommand.cpp)
add_library(feint::lab ALIAS feint_lab)
target_include_directories(feint_lab PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_lab PUBLIC feint::sim feint::world feint::motion feint::core
                                       CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
                                PRIVATE feint::warnings)
# Only the file that needs the checkout's path has it on its command line (a compiler cache then
# serves the others to a clone at another path).
set_source_files_properties(RunCommand.cpp PROPERTIES
                            COMPILE_DEFINITIONS FEINT_SCENARIOS_DIR="${FEINT_SCENARIOS_DIR}")
feint_embed_text(feint_lab kExperimentSchema
                 ${PROJECT_SOURCE_DIR}/scenarios/experiments/experiment.schema.json)
