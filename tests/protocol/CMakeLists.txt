feint_unit_tests(feint_protocol_tests
  SOURCES
    FuzzTest.cpp
    PoseCodecTest.cpp
    PoseStreamCodecTest.cpp
    ProtocolDocument.cpp
    ProtocolDocumentTest.cpp
    ProtocolVersionTest.cpp
    SchemaTest.cpp
    VectorsTest.cpp
    VectorFiles.cpp
  LIBS feint::protocol feint::core nlohmann_json::nlohmann_json)

# The JS codec's tests run on the same vectors. node 20's runner, given a directory, finds the
# *.test.js files under it and exits non-zero if any test fails.
add_test(NAME protocol_js COMMAND node --test ${CMAKE_SOURCE_DIR}/protocol/js/)
set_tests_properties(protocol_js PROPERTIES LABELS js)
