# cdecom_planning: the motion-planning layer (motion-and-planning.md §5) above the methods, like the
# harness: OMPL state space, validity checker over any method, certified motion validator, path
# certification. OMPL 1.5 from Debian (libompl-dev) ships no CMake package: found by path.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATH_SUFFIXES ompl-1.5 REQUIRED)
find_library(OMPL_LIBRARY ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)
add_library(cdecom_planning src/arm_state_space.cpp src/method_validity_checker.cpp
  src/certified_motion_validator.cpp src/path_certification.cpp src/planning_context.cpp src/path_table.cpp
  src/counted_planner.cpp)
add_library(cdecom::planning ALIAS cdecom_planning)
target_include_directories(cdecom_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OMPL's headers are third-party: include them as system headers so -Werror applies to ours only.
target_include_directories(cdecom_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})
target_link_libraries(cdecom_planning PUBLIC cdecom::methods cdecom::io cdecom::core ${OMPL_LIBRARY} Boost::filesystem)
cdecom_warnings(cdecom_planning)

# The seeded start/goal generator behind datasets/problems/ (scripts/make-planning-problems).
add_executable(make_planning_problems tools/make_planning_problems.cpp)
target_link_libraries(make_planning_problems PRIVATE cdecom_planning)
cdecom_warnings(make_planning_problems)
