# One Catch2 executable per subsystem, mirroring server/; each test case is registered with
# ctest on its own (label "unit": runs under the sanitizer preset too).
include(Catch)

add_library(feint_test_main STATIC TestMain.cpp)
target_link_libraries(feint_test_main PUBLIC Catch2::Catch2 PRIVATE feint::warnings)
target_compile_definitions(feint_test_main PUBLIC CATCH_CONFIG_ENABLE_BENCHMARKING)

# Where tests find the project's data, the shared mocap files and the built programs: a
# generated header (TestPaths.h), so that the checkout's path is on no compile command line.
configure_file(TestPaths.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/TestPaths.h @ONLY)
add_library(feint_test_paths INTERFACE)
target_include_directories(feint_test_paths INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# A sanitizer report in a test's output fails the test whatever the exit codes say: reports of
# the programs a test starts (the server, the bots) reach its output too, and not every test
# checks their exit status. Every sanitizer ends a report with such a line.
set(FEINT_SANITIZER_REPORT "(ERROR|WARNING|SUMMARY): [A-Za-z]+Sanitizer")

function(feint_unit_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE feint_test_main feint_test_paths ${ARG_LIBS} feint::warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  catch_discover_tests(${name} PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION
                                          "${FEINT_SANITIZER_REPORT}")
endfunction()

add_subdirectory(motion)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(world)
add_subdirectory(lab)
add_subdirectory(bench)
add_subdirectory(protocol)
add_subdirectory(net)
add_subdirectory(web)
add_subdirectory(fuzz)
add_subdirectory(clients)

add_test(NAME test_names_are_ctest_safe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-test-names.sh)
set_tests_properties(test_names_are_ctest_safe PROPERTIES LABELS unit)

add_test(NAME cpp_sources_are_formatted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-format.sh)
set_tests_properties(cpp_sources_are_formatted PROPERTIES LABELS unit)
