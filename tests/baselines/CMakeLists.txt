cdecom_add_test(test_arm_tessellation SOURCES test_arm_tessellation.cpp LIBS cdecom::methods)
# Each baseline family registers its own tests in its own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/fcl.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bullet.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ode.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cgal_points.cmake OPTIONAL)
# Behaviour every baseline shares, run for each of them.
cdecom_add_test(test_every_baseline SOURCES test_every_baseline.cpp LIBS cdecom::methods)
cdecom_add_test(test_collide_and_distance SOURCES test_collide_and_distance.cpp LIBS cdecom::methods)
