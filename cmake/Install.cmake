# Install rules, the CMake package (find_package(kinematic_joints)) and the pkg-config file.
include(CMakePackageConfigHelpers)

# A plugin build (KJ_PLUGIN) installs the self-contained shared library alone: its static archive would
# need the bundled SuiteSparse archives beside it.
if(KJ_PLUGIN)
  set(KJ_INSTALLED_LIBRARIES kinematic_joints)
else()
  set(KJ_INSTALLED_LIBRARIES kinematic_joints kinematic_joints_static)
endif()
install(TARGETS ${KJ_INSTALLED_LIBRARIES} EXPORT kinematic_joints-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/kinematic_joints DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT kinematic_joints-targets NAMESPACE kinematic_joints::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinematic_joints)

configure_package_config_file(cmake/kinematic_jointsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kinematic_jointsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinematic_joints)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kinematic_jointsConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinematic_jointsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/kinematic_jointsConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinematic_joints)

# Relocatable: the prefix is found from the .pc file's own place, so `cmake --install --prefix` works.
file(RELATIVE_PATH KJ_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
# A static link needs what the library links: SuiteSparseQR only where the build opted in to it.
set(KJ_PC_PRIVATE_LIBS "-lcholmod -lsuitesparseconfig -ltinyxml2 -lstdc++ -lm")
if(KJ_WITH_SPQR)
  string(PREPEND KJ_PC_PRIVATE_LIBS "-lspqr ")
endif()
configure_file(cmake/kinematic_joints.pc.in ${CMAKE_CURRENT_BINARY_DIR}/kinematic_joints.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinematic_joints.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/kinematic_joints)
