add_executable(kj_bench kj_bench.cpp)
target_link_libraries(kj_bench PRIVATE kj_reference_mechanisms)
target_compile_options(kj_bench PRIVATE ${KJ_WARNINGS})
