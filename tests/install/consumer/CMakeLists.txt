# A user's project: the README's first program, built against an installed kinematic-joints.
cmake_minimum_required(VERSION 3.20)
project(first_mechanism C)
find_package(kinematic_joints REQUIRED)
add_executable(first ${FIRST_SOURCE})
target_link_libraries(first PRIVATE kinematic_joints::kinematic_joints)
