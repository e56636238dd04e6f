feint_unit_tests(feint_lab_tests
  SOURCES
    CheckCommandTest.cpp
    ExperimentSpecTest.cpp
  LIBS feint::lab)

# The thesis' trends through the real program (feint-lab run ... --quick, about 40 s in all).
# As feint_unit_tests, but labelled "lab" rather than "unit": the release workflow runs them,
# the sanitizer workflow (labels unit, integration, browser) does not, where the simulations
# would take many minutes.
add_executable(feint_lab_trend_tests TrendTest.cpp MotionLogsTest.cpp RunRecordTest.cpp)
target_link_libraries(feint_lab_trend_tests PRIVATE feint_test_main nlohmann_json::nlohmann_json
                                                    feint::warnings)
target_link_libraries(feint_lab_trend_tests PRIVATE feint_test_paths)
target_include_directories(feint_lab_trend_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(feint_lab_trend_tests feint-lab feint-motion feint-server)
catch_discover_tests(feint_lab_trend_tests PROPERTIES LABELS lab)

# The program itself, on the shipped scenes: every one must pass `feint-lab check`.
file(GLOB FEINT_SHIPPED_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/scenes/*.json)
list(FILTER FEINT_SHIPPED_SCENES EXCLUDE REGEX "\\.schema\\.json$")
add_test(NAME feint-lab.check.shipped_scenes COMMAND feint-lab check ${FEINT_SHIPPED_SCENES})
set_tests_properties(feint-lab.check.shipped_scenes PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "ok .*arena\\.json")
# A bad file makes it exit non-zero.
add_test(NAME feint-lab.check.rejects_schema COMMAND feint-lab check
         ${PROJECT_SOURCE_DIR}/scenarios/scenes/scene.schema.json)
set_tests_properties(feint-lab.check.rejects_schema PROPERTIES LABELS unit WILL_FAIL TRUE)
# Every shipped experiment file is valid (exit 0), and the last of them is listed.
add_test(NAME feint-lab.list COMMAND feint-lab list ${PROJECT_SOURCE_DIR}/scenarios/experiments)
set_tests_properties(feint-lab.list PROPERTIES LABELS unit)
add_test(NAME feint-lab.list.names COMMAND feint-lab list ${PROJECT_SOURCE_DIR}/scenarios/experiments)
set_tests_properties(feint-lab.list.names PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "fig6_27b")
# A scene variant as a file: the name and the description say what was done to the scene.
add_test(NAME feint-lab.variant COMMAND feint-lab variant
         ${PROJECT_SOURCE_DIR}/scenarios/scenes/narrow_gap.json --seed 7003)
set_tests_properties(feint-lab.variant PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "narrow_gap_variant_7003.*")
# A scene with no goal straight ahead cannot be varied: exit 1, with the reason.
add_test(NAME feint-lab.variant.refuses COMMAND feint-lab variant
         ${PROJECT_SOURCE_DIR}/scenarios/scenes/arena.json --seed 1)
set_tests_properties(feint-lab.variant.refuses PROPERTIES LABELS unit WILL_FAIL TRUE)
