# Fuzzing harnesses of the readers of bad input (issue 16; docs/faults.md): ICGEM .gfc, IERS
# finals2000A, CelesTrak space weather, OBJ/STL meshes, YAML configs. Each harness is built
#  * in every build as fuzz_NAME_replay, which runs the committed seed corpus (and the inputs
#    of past findings) in corpus/NAME: a regression test of the default suite;
#  * with -DGRACELOOP_FUZZ=ON (clang, preset `fuzz`; tools/run-fuzzers) as the libFuzzer
#    executable fuzz_NAME, run for a bounded time by tools/run-fuzzers in CI.
set(harnesses icgem=graceloop::gravity finals2000a=graceloop::frames space_weather=graceloop::atmosphere
              mesh=graceloop::geometry yaml=graceloop::geometry)
foreach(entry ${harnesses})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  if(GRACELOOP_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${lib})
    add_test(NAME fuzz.replay_${name} COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.replay_${name} PROPERTIES LABELS unit TIMEOUT 60)
  endif()
endforeach()
