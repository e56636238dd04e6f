# Fuzz targets, one per decoder or loader (see run.sh). With FEINT_FUZZ (the "fuzz" preset,
# clang) each links libFuzzer and ASan+UBSan; otherwise each links FuzzReplayMain.cpp, a driver
# that runs it once on its committed corpus and regression inputs, so every build's ctest
# replays them (label "unit": the sanitizer preset too).
set(FEINT_FUZZ_TARGETS
  FuzzClientMessage feint::protocol
  FuzzServerMessage feint::protocol
  FuzzPoseSnapshot feint::protocol
  FuzzPoseStream feint::protocol
  FuzzContinuations feint::protocol
  FuzzRockets feint::protocol
  FuzzScene feint::world
  FuzzMotionLibrary feint::motion
  FuzzBvh feint::motion
  FuzzRoom feint::net)

while(FEINT_FUZZ_TARGETS)
  list(POP_FRONT FEINT_FUZZ_TARGETS target lib)
  if(FEINT_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp FuzzReplayMain.cpp)
  endif()
  target_link_libraries(${target} PRIVATE ${lib} feint::warnings)
  target_link_libraries(${target} PRIVATE feint_test_paths)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

  # Replay the seeds and every input a fuzzer once crashed on (regressions/<target>/).
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  if(FEINT_FUZZ)
    add_test(NAME fuzz_replay_${target} COMMAND ${target} -runs=0 ${inputs})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz)
  else()
    add_test(NAME fuzz_replay_${target} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS unit)
  endif()
endwhile()
