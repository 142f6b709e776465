# cdecom_methods: every collision method behind one interface (include/cdecom/methods/method.h):
# the exact core, the paper's algorithm, and the approximate baselines. Each baseline family adds
# its sources and libraries from its own file below (target_sources / target_link_libraries).
add_library(cdecom_methods src/make_method.cpp src/method_factories.cpp src/exact_method.cpp src/paper_method.cpp
  src/arm_tessellation.cpp)
add_library(cdecom::methods ALIAS cdecom_methods)
target_include_directories(cdecom_methods PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cdecom_methods PUBLIC cdecom::core cdecom::io)
cdecom_warnings(cdecom_methods)

include(${CMAKE_CURRENT_SOURCE_DIR}/fcl.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bullet.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ode.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cgal_points.cmake OPTIONAL)

# Motion methods (motion_method.h): certified (core) and discrete:R[:METHOD] over any method above.
target_sources(cdecom_methods PRIVATE src/motion_methods.cpp)
