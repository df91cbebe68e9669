# KJ_PLUGIN: a self-contained library. SuiteSparse's parts that the solver uses and tinyxml2 are
# compiled into it from Debian 12's own source packages (scripts/fetch-sources.sh downloads them into
# a cache outside the tree), and libstdc++ and libgcc are linked statically, so that the library needs
# only the operating system's C runtime. docs/platforms.md describes the builds.
set(KJ_SOURCE_CACHE "$ENV{HOME}/.cache/kinematic-joints/sources" CACHE PATH
  "Where scripts/fetch-sources.sh keeps Debian's source packages of the bundled dependencies")
set(KJ_SUITESPARSE_SOURCE ${KJ_SOURCE_CACHE}/suitesparse-5.12.0+dfsg)
set(KJ_TINYXML2_SOURCE ${KJ_SOURCE_CACHE}/tinyxml2-9.0.0+dfsg)
if(NOT EXISTS ${KJ_SUITESPARSE_SOURCE}/.kj-unpacked OR NOT EXISTS ${KJ_TINYXML2_SOURCE}/.kj-unpacked)
  message(STATUS "Fetching Debian's source packages of SuiteSparse and tinyxml2 into ${KJ_SOURCE_CACHE}")
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fetch-sources.sh ${KJ_SOURCE_CACHE}
    RESULT_VARIABLE kj_fetch_result OUTPUT_QUIET)
  if(NOT kj_fetch_result EQUAL 0)
    message(FATAL_ERROR "KJ_PLUGIN: scripts/fetch-sources.sh could not fetch the sources (it needs apt-get and dpkg-dev, as root)")
  endif()
endif()

# Third-party C code: their own warnings are not ours to fix.
function(kj_bundled_library name)
  add_library(${name} STATIC ${ARGN})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden)
  target_compile_options(${name} PRIVATE -w)
endfunction()

# SuiteSparse: the int versions of AMD, COLAMD and CHOLMOD's Core and Cholesky modules (LGPL-2.1+ and
# BSD-3-Clause). No Partition module (METIS; it alone needs CAMD and CCOLAMD), none of the GPL modules
# (Supernodal, MatrixOps, Modify), no SuiteSparseQR, and so no BLAS or LAPACK.
set(ss ${KJ_SUITESPARSE_SOURCE})
kj_bundled_library(kj_suitesparse_config ${ss}/SuiteSparse_config/SuiteSparse_config.c)
target_include_directories(kj_suitesparse_config SYSTEM PUBLIC ${ss}/SuiteSparse_config)
target_link_libraries(kj_suitesparse_config PRIVATE m)

set(kj_amd_sources)
foreach(part aat 1 2 dump postorder defaults post_tree order control info valid preprocess)
  list(APPEND kj_amd_sources ${ss}/AMD/Source/amd_${part}.c)
endforeach()
kj_bundled_library(kj_amd ${kj_amd_sources})
target_compile_definitions(kj_amd PRIVATE DINT)
target_include_directories(kj_amd SYSTEM PUBLIC ${ss}/AMD/Include)
target_link_libraries(kj_amd PUBLIC kj_suitesparse_config)

kj_bundled_library(kj_colamd ${ss}/COLAMD/Source/colamd.c)
target_include_directories(kj_colamd SYSTEM PUBLIC ${ss}/COLAMD/Include)
target_link_libraries(kj_colamd PUBLIC kj_suitesparse_config)

set(kj_cholmod_sources)
foreach(part aat add band change_factor common complex copy dense error factor memory sparse transpose triplet version)
  list(APPEND kj_cholmod_sources ${ss}/CHOLMOD/Core/cholmod_${part}.c)
endforeach()
foreach(part amd analyze colamd etree factorize postorder rcond resymbol rowcolcounts rowfac solve spsolve)
  list(APPEND kj_cholmod_sources ${ss}/CHOLMOD/Cholesky/cholmod_${part}.c)
endforeach()
kj_bundled_library(kj_cholmod ${kj_cholmod_sources})
target_compile_definitions(kj_cholmod PUBLIC NCHECK NPARTITION NGPL)
target_include_directories(kj_cholmod SYSTEM PUBLIC ${ss}/CHOLMOD/Include)
target_link_libraries(kj_cholmod PUBLIC kj_amd kj_colamd kj_suitesparse_config)

add_library(kj_suitesparse INTERFACE)
add_library(kj::suitesparse ALIAS kj_suitesparse)
target_compile_definitions(kj_suitesparse INTERFACE KJ_WITH_SPQR=0)
target_link_libraries(kj_suitesparse INTERFACE kj_cholmod)
unset(ss)

kj_bundled_library(kj_tinyxml2 ${KJ_TINYXML2_SOURCE}/tinyxml2.cpp)
target_include_directories(kj_tinyxml2 SYSTEM PUBLIC ${KJ_TINYXML2_SOURCE})
add_library(tinyxml2::tinyxml2 ALIAS kj_tinyxml2)
