feint_unit_tests(feint_bot_tests
  SOURCES
    BotMotionTest.cpp
    BotSpecTest.cpp
    BotStatsTest.cpp
  LIBS feint::bot feint::motion)

# Integration: the real feint-server on an ephemeral port and the real feint-bot against it
# (label "integration"; about a minute in all, run two at a time by the preset).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(case fire fire_lead watch watch_warps load flood knockout)
    add_test(NAME bot_integration_${case}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bot_integration.py
                     ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${case})
    set_tests_properties(bot_integration_${case} PROPERTIES LABELS integration TIMEOUT 150
                         FAIL_REGULAR_EXPRESSION "${FEINT_SANITIZER_REPORT}")
  endforeach()
else()
  message(STATUS "python3 not found: the bot's integration tests are not registered")
endif()
