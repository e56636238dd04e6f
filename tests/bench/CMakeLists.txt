# Benchmarks: programs that print figures; never tests that fail on time.
add_executable(feint-bench-world WorldBench.cpp)
target_link_libraries(feint-bench-world PRIVATE feint_world_test_support feint::world
                                                CLI11::CLI11 feint::warnings)
target_link_libraries(feint-bench-world PRIVATE feint_test_paths)

add_executable(feint-bench-tick TickBench.cpp)
target_link_libraries(feint-bench-tick PRIVATE feint::net CLI11::CLI11 feint::warnings)
target_link_libraries(feint-bench-tick PRIVATE feint_test_paths)

# The thesis' plain planner, the yardstick of the benchmark and of its test.
add_library(feint_reference_planner STATIC ReferencePlanner.cpp)
target_include_directories(feint_reference_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(feint_reference_planner PUBLIC feint::planner feint::world feint::motion
                                              PRIVATE feint::warnings)

add_executable(feint-bench-planner PlannerBench.cpp)
target_link_libraries(feint-bench-planner PRIVATE feint_reference_planner feint::sim feint::motion
                                                  feint::warnings)
target_link_libraries(feint-bench-planner PRIVATE feint_test_paths)

feint_unit_tests(feint_bench_tests
  SOURCES
    ReferencePlannerTest.cpp
  LIBS feint_reference_planner feint::planner feint::motion)

# The soak's 2-minute version (soak/README.md): the real feint-server with 1000 avatars and a few
# hundred feint-bot connections, faults in a round, a SIGTERM at the end. It fails on the rocket
# ledger, faults not counted, errors of healthy clients, RSS growth, an unclean exit; not on tick
# times. It loads both cores, so it runs alone. Its bots open half the full soak's connections
# (130): on the 2-core machine, bot processes of 80 and 100 connections sharing the cores with
# the server fell 5-18 s behind their streams, and then cannot answer the server's close at the
# SIGTERM within its second.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME soak_2min
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.py
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --minutes 2 --bot-scale 0.5
                   --out ${CMAKE_CURRENT_BINARY_DIR}/soak-2min)
  set_tests_properties(soak_2min PROPERTIES LABELS soak TIMEOUT 600 RUN_SERIAL TRUE)
else()
  message(STATUS "python3 not found: the soak is not registered")
endif()
