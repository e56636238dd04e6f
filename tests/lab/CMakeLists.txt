feint_unit_tests(feint_lab_tests
  SOURCES
    CheckCommandTest.cpp
  LIBS feint::lab)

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
