# The Godot 3 GDNative library of the addon: the class KinematicJointsNative over kj.h, linked to the
# library beside it (rpath $ORIGIN: the addon's bin folder holds both, the Linux one under its
# soname, libkinematic_joints.so.0, the name the GDNative library asks the loader for). KJ_GODOT_INCLUDE is the
# directory scripts/godot-headers.sh prints.
add_library(kinematic_joints_godot SHARED
  native/godot_bridge.c
  native/library.c
  native/method_support.c
  native/methods_build.c
  native/methods_nodes.c
  native/methods_read.c
  native/methods_solve.c)
target_include_directories(kinematic_joints_godot PRIVATE ${KJ_GODOT_INCLUDE})
target_link_libraries(kinematic_joints_godot PRIVATE kinematic_joints)
# Godot's generated header declares unnamed-parameter prototypes that -Wpedantic would flag: its
# directory is a system one here, our own files keep every warning.
target_include_directories(kinematic_joints_godot SYSTEM PRIVATE ${KJ_GODOT_INCLUDE})
target_compile_options(kinematic_joints_godot PRIVATE ${KJ_WARNINGS})
if(WIN32)
  set_target_properties(kinematic_joints_godot PROPERTIES PREFIX "" IMPORT_PREFIX "")  # kinematic_joints_godot.dll
endif()
# Beside the kinematic_joints library in the build tree too, and finding it only beside itself
# ($ORIGIN), as in the addon's bin folder: the tests see the layout users get.
set_target_properties(kinematic_joints_godot PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN")
if(NOT WIN32)
  target_link_libraries(kinematic_joints_godot PRIVATE m)
endif()

if(KJ_BUILD_TESTS)
  # On every platform the plugins are built for, under Wine and qemu too (label platform).
  add_executable(kj_godot_load_test ${PROJECT_SOURCE_DIR}/tests/godot/load_gdnative.c)
  target_link_libraries(kj_godot_load_test PRIVATE ${CMAKE_DL_LIBS})
  target_compile_options(kj_godot_load_test PRIVATE ${KJ_WARNINGS})
  add_dependencies(kj_godot_load_test kinematic_joints_godot)
  add_test(NAME godot_gdnative_loads COMMAND kj_godot_load_test $<TARGET_FILE:kinematic_joints_godot>)
  set_tests_properties(godot_gdnative_loads PROPERTIES LABELS platform)
endif()

if(KJ_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING)
  add_executable(kj_godot_reference ${PROJECT_SOURCE_DIR}/tests/godot/godot_reference.c)
  target_link_libraries(kj_godot_reference PRIVATE kj_reference_mechanisms)
  target_compile_options(kj_godot_reference PRIVATE ${KJ_WARNINGS})
  # The engine itself runs these: scripts/install-deps.sh installs godot3-server, so a machine
  # without it fails them rather than skipping them.
  add_test(NAME godot_addon
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/godot/run_tests.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/godot-tests
      $<TARGET_FILE:kj_godot_reference> $<TARGET_FILE:kinematic_joints_godot> $<TARGET_SONAME_FILE:kinematic_joints>
      $<$<TARGET_EXISTS:kinematic_joints_sdformat>:$<TARGET_FILE:kinematic_joints_sdformat>>)
  set_tests_properties(godot_addon PROPERTIES TIMEOUT 600)
endif()
