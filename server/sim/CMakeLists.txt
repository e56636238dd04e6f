add_library(feint_sim STATIC Simulation.cpp)
add_library(feint::sim ALIAS feint_sim)
target_include_directories(feint_sim PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_sim PUBLIC feint::planner feint::world PRIVATE feint::warnings)
