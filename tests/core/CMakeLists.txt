cdecom_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS cdecom::core)
cdecom_add_test(test_mesh SOURCES test_mesh.cpp LIBS cdecom::core)
# Each part of the core registers its own tests in its own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/kernel.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/queries.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/motion.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/self_collision.cmake OPTIONAL)
