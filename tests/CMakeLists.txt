if(CMAKE_CROSSCOMPILING)
  # GoogleTest built for the target from Debian's own sources (the googletest package).
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_CURRENT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)  # GTest::gtest_main
  target_compile_options(gtest PRIVATE -w)  # its own warnings are not ours to fix
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# A GoogleTest program: one ctest per test case natively, one per program under an emulator (Wine,
# qemu), which starts slowly.
# Label "platform": the tests that run on every platform (below, down to the trajectory hashes).
function(kj_gtest_program target label)
  if(CMAKE_CROSSCOMPILING)
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS "${label}")
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${label}")
  endif()
endfunction()

# The tests down to the cross-platform trajectories run on every platform, natively or under Wine or
# qemu (docs/platforms.md; scripts/build-plugins.sh runs them with ctest -L platform); the rest need
# the host's tools (bash, Python, Mono, MuJoCo).

add_executable(kj_api_tests
  api/test_fourbar.cpp
  api/test_delta19.cpp
  api/test_mechanisms.cpp
  api/test_limits.cpp
  api/test_residual_units.cpp
  api/test_validation.cpp
  api/test_inverse.cpp
  api/test_batch.cpp
  api/test_abi_outputs.cpp
  api/test_backends.cpp
  api/test_definitions.cpp
  api/test_json.cpp
  api/test_joint_types.cpp
  api/test_couplings.cpp
  api/test_coordinates.cpp
  api/test_example_files.cpp
  api/test_mjcf.cpp
  api/test_urdf.cpp
  api/test_assembly.cpp
  api/test_assembly_settings.cpp
  api/test_strandbeest.cpp
  api/test_correctness_regressions.cpp
  api/test_reliability.cpp
  api/test_velocities.cpp
  api/test_accelerations.cpp
  api/test_singularities.cpp
  api/test_snapshots.cpp
  api/test_joint_readouts.cpp
  api/test_readout_rebuild.cpp
  api/test_debug_draw.cpp
  api/test_terminations.cpp
  random/random_chain.cpp
  random/chain_mechanism.cpp)
if(KJ_WITH_SDFORMAT)
  target_sources(kj_api_tests PRIVATE api/test_sdformat.cpp)
  add_dependencies(kj_api_tests kinematic_joints_sdformat)  # loaded at run time
endif()
target_link_libraries(kj_api_tests PRIVATE kj_reference_mechanisms Eigen3::Eigen GTest::gtest_main)
target_compile_options(kj_api_tests PRIVATE ${KJ_WARNINGS})
target_compile_definitions(kj_api_tests PRIVATE KJ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/mechanisms"
  KJ_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models" KJ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions"
  KJ_TEST_WITH_SDFORMAT=$<BOOL:${KJ_WITH_SDFORMAT}>)
kj_gtest_program(kj_api_tests platform)

# Plain C99 over the ABI; strict flags also prove kj.h is clean C99.
add_executable(kj_abi_test c/test_abi.c)
target_link_libraries(kj_abi_test PRIVATE kj_reference_mechanisms m)
target_compile_options(kj_abi_test PRIVATE -Wall -Wextra -pedantic -Werror)
add_test(NAME c_abi COMMAND kj_abi_test)

# The C++ core on its own: constraint Jacobians and the linear algebra backends.
add_executable(kj_core_tests core/test_joint_jacobians.cpp core/test_velocity_products.cpp core/test_tree_motions.cpp core/test_assembly_budget.cpp core/test_state.cpp core/test_branch_certificate.cpp core/test_rank.cpp core/test_portable_math.cpp)
target_link_libraries(kj_core_tests PRIVATE kj_core GTest::gtest_main)
target_include_directories(kj_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the core's own headers, under test
target_compile_options(kj_core_tests PRIVATE ${KJ_WARNINGS})
kj_gtest_program(kj_core_tests platform)

# An engine's view: load the shared library at run time (dlopen; LoadLibrary on Windows), linking nothing of ours.
add_executable(kj_dlopen_test c/test_dlopen.c)
target_include_directories(kj_dlopen_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kj_dlopen_test PRIVATE ${CMAKE_DL_LIBS} m)
target_compile_options(kj_dlopen_test PRIVATE -Wall -Wextra -pedantic -Werror)
add_test(NAME dlopen_harness COMMAND kj_dlopen_test $<TARGET_FILE:kinematic_joints> ${PROJECT_SOURCE_DIR}/include/kinematic_joints/kj.h)

# The same trajectories give the same bits on every platform: each build prints the hashes, and
# scripts/test.sh compares the three platforms' (tests/platforms/compare_trajectories.sh).
add_executable(kj_trajectory_hashes platforms/trajectory_hashes.cpp random/random_chain.cpp random/chain_mechanism.cpp
  ${PROJECT_SOURCE_DIR}/src/math/portable_math.cpp)  # the portable sine for delta19's drive values
target_include_directories(kj_trajectory_hashes PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kj_trajectory_hashes PRIVATE kj_reference_mechanisms Eigen3::Eigen)
target_compile_options(kj_trajectory_hashes PRIVATE ${KJ_WARNINGS})
add_test(NAME trajectory_hashes COMMAND kj_trajectory_hashes)
set_tests_properties(c_abi dlopen_harness trajectory_hashes PROPERTIES LABELS platform)

if(CMAKE_CROSSCOMPILING)
  return()
endif()

# The C side of every ABI struct, for the bindings' layout tests.
add_executable(kj_print_layout c/print_layout.c)
target_include_directories(kj_print_layout PRIVATE ${PROJECT_SOURCE_DIR}/include)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/abi_layout.txt
  COMMAND kj_print_layout > ${CMAKE_CURRENT_BINARY_DIR}/abi_layout.txt DEPENDS kj_print_layout)
add_custom_target(kj_abi_layout ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/abi_layout.txt)

# The README's first C program, compiled from the README's own text, and built against an installed
# copy of the library with pkg-config and with find_package (tests/install/).
file(READ ${PROJECT_SOURCE_DIR}/README.md KJ_README)
string(REGEX MATCH "## A first mechanism \\(C\\).*```c\n(.*)\n```\n\nIt prints `([^`]*)`" KJ_README_MATCH "${KJ_README}")
if(NOT KJ_README_MATCH)
  message(FATAL_ERROR "README.md: the first C program or the line it prints was not found")
endif()
set(KJ_README_PROGRAM "${CMAKE_MATCH_1}")
set(KJ_README_OUTPUT "${CMAKE_MATCH_2}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_first.c "${KJ_README_PROGRAM}\n")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
add_executable(kj_readme_first ${CMAKE_CURRENT_BINARY_DIR}/readme_first.c)
target_link_libraries(kj_readme_first PRIVATE kinematic_joints)
set_target_properties(kj_readme_first PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(kj_readme_first PRIVATE -Wall -Werror)
add_test(NAME readme_first_program COMMAND bash -c "out=$($0) && [ \"$out\" = \"$1\" ] || { echo \"printed: $out\"; exit 1; }"
  $<TARGET_FILE:kj_readme_first> "${KJ_README_OUTPUT}")
if(NOT KJ_SANITIZE AND NOT KJ_SANITIZE_THREAD)
  add_test(NAME readme_first_program_installed
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_first.c
      "${KJ_README_OUTPUT}")
endif()

# Bindings, against the real shared library. Not in sanitizer builds: the interpreters are not instrumented.
if(NOT KJ_SANITIZE)
  find_program(KJ_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(KJ_DEBIAN_PYTHON)
    add_test(NAME python_binding COMMAND ${KJ_DEBIAN_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/bindings/python/tests)
    set_tests_properties(python_binding PROPERTIES ENVIRONMENT
      "KINEMATIC_JOINTS_LIBRARY=$<TARGET_FILE:kinematic_joints>;KJ_LAYOUT_FILE=${CMAKE_CURRENT_BINARY_DIR}/abi_layout.txt;MPLBACKEND=Agg")
    # The first example in Python; it prints what the C program does.
    add_test(NAME first_example_python COMMAND bash -c "out=$($0 $1) && [ \"$out\" = \"$2\" ] || { echo \"printed: $out\"; exit 1; }"
      ${KJ_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/first.py "${KJ_README_OUTPUT}")
    set_tests_properties(first_example_python PROPERTIES ENVIRONMENT
      "KINEMATIC_JOINTS_LIBRARY=$<TARGET_FILE:kinematic_joints>;PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python")
    # The package as pip and cmake --install deliver it (tests/python/test_package.sh).
    add_test(NAME python_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/test_package.sh ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR} "${KJ_README_OUTPUT}")
  endif()
endif()

# C#: the binding and its Mono tests, compiled with mcs (C# 7) and run against the real library.
if(NOT KJ_SANITIZE)
  find_program(KJ_MCS mcs)
  find_program(KJ_MONO mono)
  if(KJ_MCS AND KJ_MONO)
    file(GLOB_RECURSE KJ_CSHARP_SOURCES ${PROJECT_SOURCE_DIR}/bindings/csharp/KinematicJoints/*.cs)
    set(KJ_CSHARP_DIR ${CMAKE_CURRENT_BINARY_DIR}/csharp)
    add_custom_command(OUTPUT ${KJ_CSHARP_DIR}/KinematicJoints.dll ${KJ_CSHARP_DIR}/KinematicJointsTests.exe
      COMMAND ${CMAKE_COMMAND} -E make_directory ${KJ_CSHARP_DIR}
      COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -target:library -out:${KJ_CSHARP_DIR}/KinematicJoints.dll ${KJ_CSHARP_SOURCES}
      COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -r:${KJ_CSHARP_DIR}/KinematicJoints.dll
              -out:${KJ_CSHARP_DIR}/KinematicJointsTests.exe ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Program.cs
              ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Checks.cs
      DEPENDS ${KJ_CSHARP_SOURCES} ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Program.cs ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Checks.cs)
    add_custom_target(kj_csharp ALL DEPENDS ${KJ_CSHARP_DIR}/KinematicJointsTests.exe)
    add_test(NAME csharp_binding COMMAND ${KJ_MONO} ${KJ_CSHARP_DIR}/KinematicJointsTests.exe ${CMAKE_CURRENT_BINARY_DIR}/abi_layout.txt)
    set_tests_properties(csharp_binding PROPERTIES ENVIRONMENT
      "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:kinematic_joints>;MONO_PATH=${KJ_CSHARP_DIR}")
    # The first example in C#, compiled and run as the README says; it prints what the C program does.
    add_custom_command(OUTPUT ${KJ_CSHARP_DIR}/First.exe
      COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -r:${KJ_CSHARP_DIR}/KinematicJoints.dll -out:${KJ_CSHARP_DIR}/First.exe
              ${PROJECT_SOURCE_DIR}/examples/csharp/First.cs
      DEPENDS ${KJ_CSHARP_DIR}/KinematicJoints.dll ${PROJECT_SOURCE_DIR}/examples/csharp/First.cs)
    add_custom_target(kj_csharp_first ALL DEPENDS ${KJ_CSHARP_DIR}/First.exe)
    add_test(NAME first_example_csharp COMMAND bash -c "out=$($0 $1) && [ \"$out\" = \"$2\" ] || { echo \"printed: $out\"; exit 1; }"
      ${KJ_MONO} ${KJ_CSHARP_DIR}/First.exe "${KJ_README_OUTPUT}")
    set_tests_properties(first_example_csharp PROPERTIES ENVIRONMENT
      "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:kinematic_joints>;MONO_PATH=${KJ_CSHARP_DIR}")
    # No garbage per frame: 1000 Unity frames of SceneSolver over 100 mechanisms read 0 bytes on Mono's
    # allocation counter (bench/managed/ManagedBench.cs, which checks the counter sees an array first).
    add_custom_command(OUTPUT ${KJ_CSHARP_DIR}/ManagedBench.exe
      COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -r:${KJ_CSHARP_DIR}/KinematicJoints.dll -out:${KJ_CSHARP_DIR}/ManagedBench.exe
              ${PROJECT_SOURCE_DIR}/bench/managed/ManagedBench.cs
      DEPENDS ${KJ_CSHARP_DIR}/KinematicJoints.dll ${PROJECT_SOURCE_DIR}/bench/managed/ManagedBench.cs)
    add_custom_target(kj_csharp_managed_bench ALL DEPENDS ${KJ_CSHARP_DIR}/ManagedBench.exe)
    add_test(NAME csharp_no_garbage_per_frame COMMAND ${KJ_MONO} ${KJ_CSHARP_DIR}/ManagedBench.exe
      ${PROJECT_SOURCE_DIR}/examples/mechanisms/delta19.json --garbage-only)
    set_tests_properties(csharp_no_garbage_per_frame PROPERTIES PASS_REGULAR_EXPRESSION "^csharp garbage 0 0\n$" ENVIRONMENT
      "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:kinematic_joints>;MONO_PATH=${KJ_CSHARP_DIR}")
    # The Unity components' plain logic, run against the UnityEngine stub and the real library.
    file(GLOB KJ_UNITY_RUNTIME_SOURCES ${PROJECT_SOURCE_DIR}/bindings/unity/Runtime/*.cs)
    file(GLOB KJ_UNITY_SAMPLE_SOURCES ${PROJECT_SOURCE_DIR}/bindings/unity/Samples~/*/*.cs)
    add_custom_command(OUTPUT ${KJ_CSHARP_DIR}/UnityRuntimeTests.exe
      COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -out:${KJ_CSHARP_DIR}/UnityRuntimeTests.exe
              "${PROJECT_SOURCE_DIR}/bindings/unity/Tests~/UnityEngineStub.cs" ${KJ_UNITY_RUNTIME_SOURCES} ${KJ_CSHARP_SOURCES}
              ${KJ_UNITY_SAMPLE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/unity/UnityRuntimeTests.cs ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Checks.cs
      DEPENDS ${KJ_UNITY_SAMPLE_SOURCES} ${KJ_UNITY_RUNTIME_SOURCES} ${KJ_CSHARP_SOURCES} "${PROJECT_SOURCE_DIR}/bindings/unity/Tests~/UnityEngineStub.cs"
              ${CMAKE_CURRENT_SOURCE_DIR}/unity/UnityRuntimeTests.cs ${PROJECT_SOURCE_DIR}/bindings/csharp/Tests/Checks.cs)
    add_custom_target(kj_unity_runtime_tests ALL DEPENDS ${KJ_CSHARP_DIR}/UnityRuntimeTests.exe)
    add_test(NAME unity_runtime COMMAND ${KJ_MONO} ${KJ_CSHARP_DIR}/UnityRuntimeTests.exe)
    set_tests_properties(unity_runtime PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:kinematic_joints>")
  endif()
endif()

# The Unity components type-check against the slice of UnityEngine they use (Unity is not installed here).
if(KJ_MCS)
  file(GLOB KJ_UNITY_SOURCES ${PROJECT_SOURCE_DIR}/bindings/unity/Runtime/*.cs)
  add_test(NAME unity_components_compile COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -target:library
           -out:${CMAKE_CURRENT_BINARY_DIR}/unity_components_check.dll "${PROJECT_SOURCE_DIR}/bindings/unity/Tests~/UnityEngineStub.cs"
           ${KJ_UNITY_SOURCES} ${KJ_CSHARP_SOURCES})
  # The Editor/ scripts against the slice of UnityEditor they use, beside the runtime.
  file(GLOB KJ_UNITY_EDITOR_SOURCES ${PROJECT_SOURCE_DIR}/bindings/unity/Editor/*.cs)
  add_test(NAME unity_editor_compile COMMAND ${KJ_MCS} -langversion:7 -warnaserror -nologo -target:library
           -out:${CMAKE_CURRENT_BINARY_DIR}/unity_editor_check.dll "${PROJECT_SOURCE_DIR}/bindings/unity/Tests~/UnityEngineStub.cs"
           "${PROJECT_SOURCE_DIR}/bindings/unity/Tests~/UnityEditorStub.cs" ${KJ_UNITY_SOURCES} ${KJ_UNITY_EDITOR_SOURCES} ${KJ_CSHARP_SOURCES})
endif()

# Zero allocations per step (malloc interposed process-wide; not with ASan, which owns malloc).
if(NOT KJ_SANITIZE)
  add_executable(kj_no_allocation_test c/test_no_allocation.cpp)
  target_link_libraries(kj_no_allocation_test PRIVATE kj_reference_mechanisms)
  add_test(NAME no_allocation_per_step COMMAND kj_no_allocation_test)
endif()

# Engine threads on distinct mechanisms beside a batch: results equal single-threaded ones (and, in the
# ThreadSanitizer build of scripts/test.sh, no data race).
add_executable(kj_threads_test c/test_threads.cpp)
target_link_libraries(kj_threads_test PRIVATE kj_reference_mechanisms Threads::Threads)
add_test(NAME threads_contract COMMAND kj_threads_test)

# The kj command on the shipped example files (validate, sweep, convert, exit codes).
if(KJ_BUILD_TOOLS)
  add_test(NAME kj_command COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_kj.sh $<TARGET_FILE:kj>
    ${PROJECT_SOURCE_DIR}/examples/mechanisms ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_fourbar_sweep.py ${CMAKE_CURRENT_SOURCE_DIR}/models)
endif()

# MuJoCo as the oracle for the MJCF importer, when libmujoco-dev is installed.
find_path(KJ_TEST_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(KJ_TEST_MUJOCO_LIBRARY mujoco)
if(KJ_TEST_MUJOCO_INCLUDE AND KJ_TEST_MUJOCO_LIBRARY AND NOT KJ_SANITIZE)
  add_executable(kj_mjcf_oracle_tests oracle/test_mjcf_against_mujoco.cpp)
  target_include_directories(kj_mjcf_oracle_tests SYSTEM PRIVATE ${KJ_TEST_MUJOCO_INCLUDE})
  target_link_libraries(kj_mjcf_oracle_tests PRIVATE kinematic_joints Eigen3::Eigen tinyxml2::tinyxml2 ${KJ_TEST_MUJOCO_LIBRARY} GTest::gtest_main)
  target_compile_options(kj_mjcf_oracle_tests PRIVATE ${KJ_WARNINGS})
  target_compile_definitions(kj_mjcf_oracle_tests PRIVATE KJ_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
  gtest_discover_tests(kj_mjcf_oracle_tests DISCOVERY_TIMEOUT 60)
endif()

# Random closed chains against an independent minimal-coordinate reference (scripts/random-mechanisms.sh
# runs longer seed ranges).
add_executable(kj_random_mechanisms random/kj_random_mechanisms.cpp random/random_chain.cpp random/chain_mechanism.cpp)
target_include_directories(kj_random_mechanisms PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kj_random_mechanisms PRIVATE kinematic_joints Eigen3::Eigen)
target_compile_options(kj_random_mechanisms PRIVATE ${KJ_WARNINGS})
add_test(NAME random_mechanisms COMMAND kj_random_mechanisms --seeds 0:1000 --known ${CMAKE_CURRENT_SOURCE_DIR}/random/known_findings.txt)
# The seeds where the accelerating sweeps found the inverse's limits, on those sweeps.
add_test(NAME random_mechanisms_accelerating COMMAND kj_random_mechanisms --sweeps accelerating --seeds 2500:3100
         --known ${CMAKE_CURRENT_SOURCE_DIR}/random/known_findings.txt)

# The C ABI's internals that no call can reach in a test's time (2^32 reuses of an id's slot).
add_executable(kj_capi_tests capi/test_registry.cpp)
target_include_directories(kj_capi_tests PRIVATE ${PROJECT_SOURCE_DIR}/capi ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kj_capi_tests PRIVATE kinematic_joints_static Eigen3::Eigen GTest::gtest_main)
target_compile_options(kj_capi_tests PRIVATE ${KJ_WARNINGS})
kj_gtest_program(kj_capi_tests host)

# Fuzz targets: the kept corpus and every input that once failed, replayed (tests/fuzz, scripts/fuzz.sh).
add_subdirectory(fuzz)

# The tree stays in the repository's style (.clang-format); needs git and clang-format.
find_program(KJ_CLANG_FORMAT NAMES clang-format-14 clang-format)
find_program(KJ_GIT git)
if(KJ_CLANG_FORMAT AND KJ_GIT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME source_format COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${KJ_CLANG_FORMAT} bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
endif()

# The layers (docs/solver-design.md, "Layers"): the formats use kj.h only, src/'s folders include no loop.
add_test(NAME include_layers COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})

# The ABI gate (scripts/check-abi.sh): abidiff against the last release's dump in tests/abi. It needs
# the debug information of the sanitizer build (RelWithDebInfo), where the test command runs it.
find_program(KJ_ABIDIFF abidiff)
if(KJ_ABIDIFF AND CMAKE_BUILD_TYPE MATCHES "RelWithDebInfo|Debug")
  add_test(NAME abi_compatibility COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-abi.sh $<TARGET_FILE:kinematic_joints>)
  add_test(NAME abi_gate_flags_a_break COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-abi.sh $<TARGET_FILE:kinematic_joints> --self-test)
endif()
