cmake_minimum_required(VERSION 3.22)
project(kinematic_joints VERSION 0.1.0 LANGUAGES C CXX)

option(KJ_BUILD_TESTS "Build the test suite" ON)
option(KJ_BUILD_EXAMPLES "Build the demo" ON)
option(KJ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KJ_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(KJ_PLUGIN "A self-contained library: SuiteSparse and tinyxml2 compiled in, libstdc++ linked statically (docs/platforms.md)" OFF)
option(KJ_BUILD_FUZZERS "Build the libFuzzer programs of tests/fuzz (clang; implies KJ_SANITIZE)" OFF)
option(KJ_FUZZ_CAMPAIGN "With KJ_BUILD_FUZZERS: the campaign build, for throughput (UBSan trapping, no ASan; docs/reliability.md)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(WIN32)
  # Programs find the DLL beside them; all link MinGW's C++ runtime statically, as the DLL does.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-static>)
  add_compile_definitions(_USE_MATH_DEFINES)  # M_PI in <math.h>, which the examples and tests use
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)

set(KJ_WARNINGS -Wall -Wextra -Wpedantic -Werror)
# The same bits on every platform (docs/platforms.md): no fused multiply-adds the source does not write
# (arm64's compiler fuses by default) and no value-changing optimisation.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  # Eigen's NEON multiply-add is the fused instruction wherever the target has FMA (every arm64 does);
  # without the feature macro it multiplies and adds, as SSE2 does on x86_64.
  add_compile_options(-U__ARM_FEATURE_FMA)
endif()
if(KJ_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KJ_BUILD_FUZZERS needs clang (CXX=clang++ CC=clang), whose libFuzzer it links")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(KJ_FUZZ_CAMPAIGN)
    # Undefined behaviour traps without a runtime; memory errors are the replays' to find, under
    # ASan + UBSan in the test command, for every input a campaign keeps. The function-type check
    # leaves too: without its runtime it compares type_info addresses, which differ between the
    # library and the program, and traps on every call through a pointer (the replays keep it).
    add_compile_options(-fsanitize=undefined -fsanitize-trap=undefined -fno-sanitize=function,vptr -fno-omit-frame-pointer)
    add_compile_options(-fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignore.txt)
  else()
    set(KJ_SANITIZE ON)
  endif()
endif()
if(KJ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KJ_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# The solver core: C++, no knowledge of the C ABI.
add_library(kj_core OBJECT
  src/model/mechanism.cpp
  src/model/model.cpp
  src/model/state.cpp
  src/model/state_snapshot.cpp
  src/model/joint_values.cpp
  src/model/input_checks.cpp
  src/model/coupling.cpp
  src/math/portable_math.cpp
  src/kinematics/rigid_motion.cpp
  src/kinematics/placement.cpp
  src/kinematics/floating_groups.cpp
  src/solve/solver_workspace.cpp
  src/solve/workspaces.cpp
  src/solve/evaluation.cpp
  src/solve/coupling_rows.cpp
  src/solve/solver.cpp
  src/solve/driven_chains.cpp
  src/solve/motion_predictor.cpp
  src/solve/phases.cpp
  src/solve/phase_solver.cpp
  src/solve/inverse.cpp
  src/solve/drive_space_newton.cpp
  src/analysis/validation.cpp
  src/analysis/rank.cpp
  src/solve/idle_spin.cpp
  src/solve/constraint_singularity.cpp
  src/analysis/singularity.cpp
  src/analysis/joint_readout.cpp
  src/analysis/debug_draw.cpp
  src/motion/motion_rows.cpp
  src/motion/velocity.cpp
  src/motion/acceleration.cpp
  src/assembly/tree.cpp
  src/assembly/assembler.cpp
  src/joints/joint_type.cpp
  src/joints/velocity_products.cpp
  src/joints/revolute.cpp
  src/joints/prismatic.cpp
  src/joints/spherical.cpp
  src/joints/universal.cpp
  src/joints/cylindrical.cpp
  src/joints/planar.cpp
  src/joints/screw.cpp
  src/joints/point_on_line.cpp
  src/joints/point_in_plane.cpp
  src/joints/distance.cpp
  src/linear/cholmod_system.cpp
  src/linear/fixed_pattern_ldl.cpp
  src/linear/block_cholesky.cpp
  src/linear/dense_system.cpp)
# src/ is the core's own: nothing outside the library includes its headers by their short names.
target_include_directories(kj_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kj_core PUBLIC Eigen3::Eigen kj::suitesparse)
target_compile_options(kj_core PRIVATE ${KJ_WARNINGS})
if(KJ_BUILD_FUZZERS)
  # Comparison tracing in the numeric core cost the campaigns four fifths of their time; edges stay covered.
  target_compile_options(kj_core PRIVATE -fno-sanitize-coverage=trace-cmp)
endif()
set_target_properties(kj_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(KJ_CAPI_SOURCES capi/guard.cpp capi/registry.cpp capi/api_library.cpp capi/api_build.cpp capi/api_couplings.cpp capi/api_coordinates.cpp capi/api_state.cpp capi/api_motion.cpp capi/api_singularity.cpp capi/api_snapshot.cpp capi/api_readout.cpp capi/api_debug_draw.cpp
  capi/api_inverse.cpp capi/api_batch.cpp capi/worker_pool.cpp capi/api_files.cpp formats/file_limits.cpp formats/json_format.cpp formats/mjcf_import.cpp formats/urdf_import.cpp)
if(CMAKE_CROSSCOMPILING)
  # Header-only, from the host's package; its CMake package would put the host's /usr/include on the
  # target's include path, so only its own directory is given.
  find_path(KJ_NLOHMANN_JSON_HEADER nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/host_headers)
  file(CREATE_LINK ${KJ_NLOHMANN_JSON_HEADER}/nlohmann ${CMAKE_CURRENT_BINARY_DIR}/host_headers/nlohmann SYMBOLIC)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/host_headers)
else()
  find_package(nlohmann_json 3 REQUIRED)
endif()
# SDFormat import through libsdformat (libsdformat-dev), in a plugin the library loads on first use.
# Linux only: libsdformat is not built for Windows or cross targets here, and those builds say that
# SDFormat import is not in them.
if(NOT CMAKE_CROSSCOMPILING AND NOT WIN32)
  find_package(sdformat12 QUIET CONFIG)
endif()
option(KJ_WITH_SDFORMAT "Build the SDFormat import plugin (libsdformat)" ${sdformat12_FOUND})
list(APPEND KJ_CAPI_SOURCES formats/sdformat_plugin.cpp)

# The C ABI and the file formats, compiled once for both libraries.
add_library(kj_capi OBJECT ${KJ_CAPI_SOURCES})
target_include_directories(kj_capi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kj_capi PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json tinyxml2::tinyxml2 kj::suitesparse)
target_compile_definitions(kj_capi PRIVATE KJ_BUILDING_LIBRARY)
target_compile_options(kj_capi PRIVATE ${KJ_WARNINGS})
set_target_properties(kj_capi PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The shared library engines load: only kj_* is exported.
add_library(kinematic_joints SHARED $<TARGET_OBJECTS:kj_capi> $<TARGET_OBJECTS:kj_core>)
add_library(kinematic_joints::kinematic_joints ALIAS kinematic_joints)
target_include_directories(kinematic_joints PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(kinematic_joints PRIVATE src)
find_package(Threads REQUIRED)
target_link_libraries(kinematic_joints PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> tinyxml2::tinyxml2 kj::suitesparse Threads::Threads)
target_compile_definitions(kinematic_joints PRIVATE KJ_BUILDING_LIBRARY)
target_link_libraries(kinematic_joints PRIVATE ${CMAKE_DL_LIBS})
if(KJ_WITH_SDFORMAT)
  add_library(kinematic_joints_sdformat MODULE formats/sdformat/sdformat_import.cpp)
  # libsdformat falls back to urdfdom, which logs through console_bridge: silenced in the plugin.
  find_package(console_bridge REQUIRED CONFIG)
  target_link_libraries(kinematic_joints_sdformat PRIVATE kinematic_joints sdformat12::sdformat12 console_bridge::console_bridge)
  target_compile_options(kinematic_joints_sdformat PRIVATE ${KJ_WARNINGS})
  # ignition-math pulls in <regex>, where g++ 12 under ASan reports a false maybe-uninitialized.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(kinematic_joints_sdformat PRIVATE -Wno-maybe-uninitialized)
  endif()
  set_target_properties(kinematic_joints_sdformat PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} INSTALL_RPATH "$ORIGIN")
  install(TARGETS kinematic_joints_sdformat LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
target_compile_options(kinematic_joints PRIVATE ${KJ_WARNINGS})
# Only kj_* leaves the library: a version script for GNU ld on ELF, an exported-symbols list for
# Apple's ld64, and on Windows the KJ_API dllexport marks alone (a DLL exports nothing else).
if(APPLE)
  set(KJ_EXPORTS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/capi/kinematic_joints.exports)
  target_link_options(kinematic_joints PRIVATE "LINKER:-exported_symbols_list,${KJ_EXPORTS_FILE}")
elseif(NOT WIN32)
  set(KJ_EXPORTS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/capi/kinematic_joints.map)
  target_link_options(kinematic_joints PRIVATE "LINKER:--version-script=${KJ_EXPORTS_FILE}")
endif()
# clang's sanitizer runtimes (and libFuzzer's coverage counters) live in the executable, so a sanitized
# or instrumented clang library has undefined symbols.
if(NOT APPLE AND NOT ((KJ_SANITIZE OR KJ_BUILD_FUZZERS) AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  target_link_options(kinematic_joints PRIVATE LINKER:--no-undefined)
endif()
if(KJ_PLUGIN)
  # The C++ runtime inside: a player's or an editor's machine has only the system's C runtime.
  if(WIN32)
    target_link_options(kinematic_joints PRIVATE -static)  # libstdc++, libgcc and winpthread
  elseif(NOT APPLE)
    target_link_options(kinematic_joints PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endif()
if(WIN32)
  # kinematic_joints.dll, the name C#'s DllImport("kinematic_joints") looks for; import library beside it.
  set_target_properties(kinematic_joints PROPERTIES PREFIX "" IMPORT_PREFIX "")
endif()
set_target_properties(kinematic_joints PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS "${KJ_EXPORTS_FILE}")

# The static variant (links CHOLMOD dynamically: Debian's CHOLMOD archives are not PIC).
add_library(kinematic_joints_static STATIC $<TARGET_OBJECTS:kj_capi> $<TARGET_OBJECTS:kj_core>)
add_library(kinematic_joints::kinematic_joints_static ALIAS kinematic_joints_static)
target_include_directories(kinematic_joints_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(kinematic_joints_static PRIVATE src)
target_link_libraries(kinematic_joints_static PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_link_libraries(kinematic_joints_static PUBLIC kj::suitesparse tinyxml2::tinyxml2 Threads::Threads stdc++ m)
target_compile_options(kinematic_joints_static PRIVATE ${KJ_WARNINGS})
target_link_libraries(kinematic_joints_static PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(kinematic_joints_static PROPERTIES OUTPUT_NAME kinematic_joints
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# A cross build (cmake/toolchains) builds the library and the tests that run under Wine or qemu.
if(CMAKE_CROSSCOMPILING)
  set(KJ_HOST_PROGRAMS OFF)
else()
  set(KJ_HOST_PROGRAMS ON)
endif()
option(KJ_BUILD_BENCH "Build the benchmark program kj_bench" ${KJ_HOST_PROGRAMS})
option(KJ_BUILD_TOOLS "Build the kj command" ${KJ_HOST_PROGRAMS})
if(KJ_BUILD_TOOLS)
  add_subdirectory(tools/kj)
endif()
if(KJ_BUILD_TESTS)
  enable_testing()
endif()
set(KJ_GODOT_INCLUDE "" CACHE PATH "GDNative headers (scripts/godot-headers.sh): builds the Godot addon's library")
if(KJ_GODOT_INCLUDE)
  add_subdirectory(bindings/godot)
endif()
if(KJ_BUILD_EXAMPLES OR KJ_BUILD_TESTS OR KJ_BUILD_BENCH)
  add_subdirectory(examples)
endif()
if(KJ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
if(NOT CMAKE_CROSSCOMPILING)
  include(cmake/Python.cmake)
endif()
