add_executable(kj_bench kj_bench.cpp coupled_mechanisms.cpp)
target_link_libraries(kj_bench PRIVATE kj_reference_mechanisms)
target_compile_options(kj_bench PRIVATE ${KJ_WARNINGS})
target_compile_definitions(kj_bench PRIVATE KJ_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/models")

# The peers run in the same program, each on when its Debian package is installed.
find_path(KJ_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(KJ_MUJOCO_LIBRARY mujoco)
set(kj_have_mujoco OFF)
if(KJ_MUJOCO_INCLUDE AND KJ_MUJOCO_LIBRARY)
  set(kj_have_mujoco ON)
endif()
find_package(Simbody QUIET CONFIG)
option(KJ_BENCH_MUJOCO "Run MuJoCo (libmujoco-dev) on delta19 in kj_bench" ${kj_have_mujoco})
option(KJ_BENCH_SIMBODY "Run Simbody (libsimbody-dev) on delta19 in kj_bench" ${Simbody_FOUND})

if(KJ_BENCH_MUJOCO)
  # Debian's mujoco CMake target names a qhull include folder that is not installed: link the library directly.
  target_sources(kj_bench PRIVATE peers/mujoco_delta19.cpp)
  target_include_directories(kj_bench SYSTEM PRIVATE ${KJ_MUJOCO_INCLUDE})
  target_link_libraries(kj_bench PRIVATE ${KJ_MUJOCO_LIBRARY})
  target_compile_definitions(kj_bench PRIVATE KJ_BENCH_MUJOCO=1)
endif()
if(KJ_BENCH_SIMBODY)
  if(NOT Simbody_FOUND)
    message(FATAL_ERROR "KJ_BENCH_SIMBODY needs libsimbody-dev")
  endif()
  target_sources(kj_bench PRIVATE peers/simbody_delta19.cpp)
  target_include_directories(kj_bench SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(kj_bench PRIVATE ${Simbody_LIBRARIES})
  target_compile_definitions(kj_bench PRIVATE KJ_BENCH_SIMBODY=1)
  # Debian's Simbody crashes in realizeTopology() when its callers are built with NDEBUG, and its
  # headers' comparison operators are ambiguous under C++20's reversed candidates.
  set_source_files_properties(peers/simbody_delta19.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG;-std=c++17")
endif()
message(STATUS "kj_bench peers: MuJoCo ${KJ_BENCH_MUJOCO}, Simbody ${KJ_BENCH_SIMBODY}")

# A smoke run of every case in the release build: it must run, never how fast (speed lives in docs/performance.md).
if(KJ_BUILD_TESTS AND NOT KJ_SANITIZE AND NOT KJ_SANITIZE_THREAD)
  add_test(NAME bench_quick_runs COMMAND kj_bench --quick --json)
endif()

# The native side of the managed callers' bench (bench/managed/run.sh runs it beside C# and Python).
add_executable(kj_managed_native managed/native_steps.c)
target_link_libraries(kj_managed_native PRIVATE kinematic_joints m)
target_compile_options(kj_managed_native PRIVATE ${KJ_WARNINGS})

# Big mechanisms' steps and peak memory, one size per process (docs/performance.md).
add_executable(kj_scale scale.cpp)
target_link_libraries(kj_scale PRIVATE kj_reference_mechanisms)
target_compile_options(kj_scale PRIVATE ${KJ_WARNINGS})
