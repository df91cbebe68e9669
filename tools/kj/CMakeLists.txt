# kj: the command-line tool, on the C ABI alone, installed with the library.
find_package(CLI11 REQUIRED CONFIG)
add_executable(kj main.cpp commands.cpp cli_support.cpp sweep.cpp limits_diagnosis.cpp mechanism_file.cpp suggest.cpp)
target_link_libraries(kj PRIVATE kinematic_joints CLI11::CLI11)
target_compile_options(kj PRIVATE ${KJ_WARNINGS})
set_target_properties(kj PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS kj RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET kinematic_joints_sdformat)
  add_dependencies(kj kinematic_joints_sdformat)  # kj reads .sdf through the plugin
endif()
