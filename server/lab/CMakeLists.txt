add_library(feint_lab STATIC CheckCommand.cpp)
add_library(feint::lab ALIAS feint_lab)
target_include_directories(feint_lab PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_lab PUBLIC feint::world feint::motion feint::core CLI11::CLI11
                                       nlohmann_json::nlohmann_json PRIVATE feint::warnings)
