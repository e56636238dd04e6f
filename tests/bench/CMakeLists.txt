# Benchmarks: programs that print figures; never tests that fail on time.
add_executable(feint-bench-world WorldBench.cpp)
target_link_libraries(feint-bench-world PRIVATE feint_world_test_support feint::world
                                                CLI11::CLI11 feint::warnings)
target_compile_definitions(feint-bench-world PRIVATE ${FEINT_TEST_DEFINES})

add_executable(feint-bench-tick TickBench.cpp)
target_link_libraries(feint-bench-tick PRIVATE feint::net CLI11::CLI11 feint::warnings)
target_compile_definitions(feint-bench-tick PRIVATE ${FEINT_TEST_DEFINES})
add_executable(feint-bench-planner PlannerBench.cpp)
target_link_libraries(feint-bench-planner PRIVATE feint::sim feint::motion feint::warnings)
target_compile_definitions(feint-bench-planner PRIVATE ${FEINT_TEST_DEFINES})
