# Third-party libraries, all from Debian packages (dependencies.txt lists them). A plugin build
# (KJ_PLUGIN) compiles SuiteSparse and tinyxml2 in from Debian's source packages instead (Bundled.cmake).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(KJ_PLUGIN)
  include(${CMAKE_CURRENT_LIST_DIR}/Bundled.cmake)
  return()
endif()

find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
option(KJ_WITH_SPQR "Use SuiteSparseQR (GPL) instead of Eigen's SparseQR for the rank of large mechanisms in validation" OFF)
if(KJ_WITH_SPQR)
  find_library(SPQR_LIBRARY spqr REQUIRED)
else()
  set(SPQR_LIBRARY "")
endif()
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(kj_suitesparse INTERFACE)
add_library(kj::suitesparse ALIAS kj_suitesparse)
target_include_directories(kj_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_compile_definitions(kj_suitesparse INTERFACE KJ_WITH_SPQR=$<BOOL:${KJ_WITH_SPQR}>)
target_link_libraries(kj_suitesparse INTERFACE ${SPQR_LIBRARY} ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
install(TARGETS kj_suitesparse EXPORT kinematic_joints-targets)

find_package(tinyxml2 REQUIRED CONFIG)
