# Fuzz harnesses (issue 11): each is built twice.
# - Always: fuzz_replay_<name>, the harness with a plain main that replays its seed corpus
#   (configs/, assets/robots/, fuzz/corpus/<name>/: the inputs that ever crashed live there too)
#   as a ctest of the normal build.
# - With -DPOLYFORM_FUZZ=ON and clang (scripts/fuzz.sh): fuzz_<name>, linked with libFuzzer.
function(polyform_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS;CORPUS" ${ARGN})
  add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${ARG_LIBS} polyform_warnings)
  add_test(NAME FuzzCorpus.${name} COMMAND fuzz_replay_${name} ${ARG_CORPUS} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  set_tests_properties(FuzzCorpus.${name} PROPERTIES LABELS fuzz)
  if(POLYFORM_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} polyform_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

polyform_fuzzer(experiment LIBS polyform_experiment CORPUS "${PROJECT_SOURCE_DIR}/configs")
polyform_fuzzer(robot_model LIBS polyform_models CORPUS "${PROJECT_SOURCE_DIR}/assets/robots")
polyform_fuzzer(trajectory_csv LIBS polyform_run)
polyform_fuzzer(sweep_file LIBS polyform_sweep CORPUS "${PROJECT_SOURCE_DIR}/configs/sweeps")
set(sweep_dir POLYFORM_SWEEP_DIR="${PROJECT_SOURCE_DIR}/configs/sweeps")
target_compile_definitions(fuzz_replay_sweep_file PRIVATE ${sweep_dir})
if(POLYFORM_FUZZ)
  target_compile_definitions(fuzz_sweep_file PRIVATE ${sweep_dir})
endif()
