# One fuzz target per reader and one each for the settings and session files. With
# PUTTKIN_BUILD_FUZZERS (clang) they are libFuzzer programs (scripts/fuzz.sh runs them); in every other build they are
# linked with a replay driver and ctest replays the seed corpus through them.
set(PUTTKIN_FUZZ_TARGETS xsens_mt_manager xsens_dot numeric_table vicon_csv c3d detect_format
                          settings_file session_file)

foreach(name IN LISTS PUTTKIN_FUZZ_TARGETS)
  if(PUTTKIN_BUILD_FUZZERS)
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_target.h)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_target.h replay_main.cpp)
    add_test(NAME fuzz_replay.${name}
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz)
  endif()
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE puttkin_core)
endforeach()
