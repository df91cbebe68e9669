# The Python package: installed beside the library by `cmake --install`, and built as a wheel that
# carries the library inside it (target python_wheel). Debian's interpreter first: a python3 of the
# user's own (pyenv, conda) may sit earlier on PATH without the system's NumPy.
find_program(KJ_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(KJ_PYTHON NAMES python3)
option(KJ_INSTALL_PYTHON "Install the Python package with the library" ON)
if(NOT KJ_PYTHON)
  return()
endif()

# Where this interpreter looks for packages under a prefix: lib/python3.11/dist-packages on Debian.
execute_process(COMMAND ${KJ_PYTHON} -c
  "import sys; v = sys.version_info; print(f'lib/python{v[0]}.{v[1]}/' + ('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'))"
  OUTPUT_VARIABLE KJ_DEFAULT_PYTHONDIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(KJ_INSTALL_PYTHONDIR "${KJ_DEFAULT_PYTHONDIR}" CACHE STRING "Python package directory, relative to the install prefix")

set(KJ_PYTHON_SOURCE ${PROJECT_SOURCE_DIR}/bindings/python)
if(KJ_INSTALL_PYTHON)
  # The package finds the library from its own place, so that the prefix can move.
  file(RELATIVE_PATH KJ_PYTHON_TO_LIBDIR /prefix/${KJ_INSTALL_PYTHONDIR}/kinematic_joints /prefix/${CMAKE_INSTALL_LIBDIR})
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/python/_install_location.py CONTENT
    "\"\"\"Written by cmake --install: the library's directory, relative to this package.\"\"\"\nLIBRARY_DIRECTORY = \"@KJ_PYTHON_TO_LIBDIR@\"\n" @ONLY)
  install(DIRECTORY ${KJ_PYTHON_SOURCE}/kinematic_joints DESTINATION ${KJ_INSTALL_PYTHONDIR}
    FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/python/_install_location.py DESTINATION ${KJ_INSTALL_PYTHONDIR}/kinematic_joints)
endif()

# python_wheel: dist/kinematic_joints-VERSION-TAG.whl with the library (and the SDFormat plugin,
# which finds the library through its $ORIGIN run path) inside the package (scripts/make-wheel.sh).
set(KJ_WHEEL_DIR ${CMAKE_CURRENT_BINARY_DIR}/python/dist)
set(KJ_WHEEL_PLUGIN "")
if(TARGET kinematic_joints_sdformat)
  set(KJ_WHEEL_PLUGIN $<TARGET_FILE:kinematic_joints_sdformat>)
endif()
add_custom_target(python_wheel
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${KJ_WHEEL_DIR}
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-wheel.sh ${KJ_WHEEL_DIR} $<TARGET_FILE:kinematic_joints> libkinematic_joints.so.0 ${KJ_WHEEL_PLUGIN}
  DEPENDS kinematic_joints
  COMMENT "Building the Python wheel in ${KJ_WHEEL_DIR}"
  VERBATIM)
