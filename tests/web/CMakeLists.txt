# The browser client's tests (web/): JS unit tests under node's test runner (the pose
# evaluator against the shared pose vectors, the lab result reader, the protocol codec's own
# vectors), and browser tests that drive the system's Chromium through playwright-core against
# the real feint-server binary (label "browser"). Screenshots land in build/web-artifacts/.
find_program(FEINT_NODE node)
if(NOT FEINT_NODE)
  message(STATUS "node not found: the web client's tests are not registered")
  return()
endif()

set(FEINT_WEB_DIR ${PROJECT_SOURCE_DIR}/web)

add_test(NAME web_unit
  COMMAND ${FEINT_NODE} --test ${FEINT_WEB_DIR}/test/unit/ ${PROJECT_SOURCE_DIR}/protocol/js/
  WORKING_DIRECTORY ${FEINT_WEB_DIR})
set_tests_properties(web_unit PROPERTIES LABELS "js;web")

# One entry per browser test file; they share one Chromium budget, so they never overlap.
foreach(name client shooter pilot spectator lab crowd replay stream game sound neighbours)
  add_test(NAME web_browser_${name}
    COMMAND ${FEINT_NODE} --test ${FEINT_WEB_DIR}/test/browser/${name}.test.js
    WORKING_DIRECTORY ${FEINT_WEB_DIR})
  set_tests_properties(web_browser_${name} PROPERTIES
    LABELS "browser;web"
    TIMEOUT 300
    RESOURCE_LOCK feint_browser
    FAIL_REGULAR_EXPRESSION "${FEINT_SANITIZER_REPORT}"
    ENVIRONMENT "FEINT_SERVER_BIN=$<TARGET_FILE:feint-server>;FEINT_LAB_BIN=$<TARGET_FILE:feint-lab>;FEINT_BOT_BIN=$<TARGET_FILE:feint-bot>;FEINT_WEB_ARTIFACTS=${CMAKE_BINARY_DIR}/web-artifacts")
endforeach()
