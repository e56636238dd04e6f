# Integration tests: the real feint-server binary over loopback sockets.
add_executable(feint_net_tests RoomTest.cpp ServerTest.cpp StreamTest.cpp)
target_link_libraries(feint_net_tests PRIVATE feint_test_main feint_asio websocketpp::websocketpp
                                              nlohmann_json::nlohmann_json Threads::Threads
                                              feint::warnings)
target_link_libraries(feint_net_tests PRIVATE feint_test_paths feint::protocol)
add_dependencies(feint_net_tests feint-server feint-motion)
catch_discover_tests(feint_net_tests PROPERTIES LABELS integration
                     FAIL_REGULAR_EXPRESSION "${FEINT_SANITIZER_REPORT}"
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The default room's dodging over a minute of wall time: release only (label lab), alone.
add_executable(feint_default_room_tests DefaultRoomTest.cpp)
target_link_libraries(feint_default_room_tests PRIVATE feint_test_main feint_test_paths
                                                       nlohmann_json::nlohmann_json feint::warnings)
add_dependencies(feint_default_room_tests feint-server feint-bot)
catch_discover_tests(feint_default_room_tests PROPERTIES LABELS lab RUN_SERIAL TRUE TIMEOUT 180)

# The Agones SDK client against a fake SDK server, in process and through the real feint-server.
# AgonesSdk.cpp is compiled in here so the in-process cases do not depend on feint_net's list.
add_executable(feint_agones_tests AgonesSdkTest.cpp ${PROJECT_SOURCE_DIR}/server/net/AgonesSdk.cpp)
target_include_directories(feint_agones_tests PRIVATE ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_agones_tests PRIVATE feint_test_main feint_asio websocketpp::websocketpp
                                                 nlohmann_json::nlohmann_json spdlog::spdlog
                                                 Threads::Threads feint::warnings)
target_link_libraries(feint_agones_tests PRIVATE feint_test_paths)
add_dependencies(feint_agones_tests feint-server)
catch_discover_tests(feint_agones_tests PROPERTIES LABELS integration
                     FAIL_REGULAR_EXPRESSION "${FEINT_SANITIZER_REPORT}"
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The Agones manifests against the Agones 1.38 CRD field lists (docker/k8s/check-manifests.py),
# and the check itself refusing a broken set.
add_test(NAME deploy.agones_manifests
         COMMAND python3 ${PROJECT_SOURCE_DIR}/docker/k8s/check-manifests.py)
add_test(NAME deploy.agones_manifests_refuse_bad
         COMMAND python3 ${PROJECT_SOURCE_DIR}/docker/k8s/check-manifests.py
                 ${PROJECT_SOURCE_DIR}/docker/k8s/testdata/bad)
set_tests_properties(deploy.agones_manifests deploy.agones_manifests_refuse_bad
                     PROPERTIES LABELS deploy)
set_tests_properties(deploy.agones_manifests_refuse_bad PROPERTIES
                     PASS_REGULAR_EXPRESSION "spec\\.template\\.spec\\.helth: not a field")

# In-process pieces of the server.
feint_unit_tests(feint_net_unit_tests SOURCES LatencyHistogramTest.cpp RoomGameTest.cpp
                 InterestTest.cpp SampledPosesTest.cpp SlowConsumerTest.cpp StreamSplitTest.cpp
                 SubscriptionsTest.cpp RoomStreamTest.cpp
                 LIBS feint::net feint_world_test_support)
