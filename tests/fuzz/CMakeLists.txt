# Fuzz targets. Each target builds twice: a replay program (any compiler; the test command replays the
# kept corpus and every input that once failed) and, with -DKJ_BUILD_FUZZERS=ON under clang, a libFuzzer
# program for campaigns (scripts/fuzz.sh).
set(KJ_FUZZ_TARGETS api_sequence json mjcf urdf)
if(KJ_WITH_SDFORMAT)
  list(APPEND KJ_FUZZ_TARGETS sdformat)
endif()
set(KJ_FUZZ_FORMAT_json 1)
set(KJ_FUZZ_FORMAT_mjcf 2)
set(KJ_FUZZ_FORMAT_urdf 3)
set(KJ_FUZZ_FORMAT_sdformat 4)

function(kj_fuzz_program program target)
  if(target STREQUAL "api_sequence")
    target_sources(${program} PRIVATE fuzz_api_sequence.cpp mechanism_snapshot.cpp)
  else()
    target_sources(${program} PRIVATE fuzz_file_reader.cpp mechanism_snapshot.cpp)
    target_compile_definitions(${program} PRIVATE KJ_FUZZ_FORMAT=${KJ_FUZZ_FORMAT_${target}})
  endif()
  target_compile_definitions(${program} PRIVATE KJ_FUZZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/mechanisms")
  target_link_libraries(${program} PRIVATE kinematic_joints)
  target_compile_options(${program} PRIVATE ${KJ_WARNINGS})
  if(TARGET kinematic_joints_sdformat)
    add_dependencies(${program} kinematic_joints_sdformat)  # loaded at run time
  endif()
endfunction()

foreach(target IN LISTS KJ_FUZZ_TARGETS)
  add_executable(kj_fuzz_replay_${target} replay_main.cpp)
  kj_fuzz_program(kj_fuzz_replay_${target} ${target})
  add_test(NAME fuzz_replay_${target} COMMAND kj_fuzz_replay_${target}
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 120)
  if(KJ_BUILD_FUZZERS)
    add_executable(kj_fuzz_${target})
    kj_fuzz_program(kj_fuzz_${target} ${target})
    target_link_options(kj_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
