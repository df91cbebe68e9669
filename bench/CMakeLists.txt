add_executable(kj_bench kj_bench.cpp)
target_link_libraries(kj_bench PRIVATE kj_reference_mechanisms)
target_compile_options(kj_bench PRIVATE ${KJ_WARNINGS})

# A smoke run of every case in the release build: it must run, never how fast (speed lives in docs/performance.md).
if(KJ_BUILD_TESTS AND NOT KJ_SANITIZE AND NOT KJ_SANITIZE_THREAD)
  add_test(NAME bench_quick_runs COMMAND kj_bench --quick --json)
endif()
