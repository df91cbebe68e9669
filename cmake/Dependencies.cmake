# Third-party libraries, all from Debian packages (dependencies.txt lists them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SPQR_LIBRARY spqr REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(kj_suitesparse INTERFACE)
add_library(kj::suitesparse ALIAS kj_suitesparse)
target_include_directories(kj_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(kj_suitesparse INTERFACE ${SPQR_LIBRARY} ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
install(TARGETS kj_suitesparse EXPORT kinematic_joints-targets)
