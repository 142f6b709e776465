# libcdecom_core: kinematics, exact solids and queries, object BVH, the paper's algorithm.
# Depends on Eigen only: no I/O, no printing, nothing from FCL, Bullet, CGAL or assimp.
file(GLOB_RECURSE CDECOM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(cdecom_core ${CDECOM_CORE_SOURCES})
add_library(cdecom::core ALIAS cdecom_core)
set_target_properties(cdecom_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(cdecom_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cdecom_core PUBLIC Eigen3::Eigen)
target_compile_features(cdecom_core PUBLIC cxx_std_17)
cdecom_warnings(cdecom_core)
# Batch queries run on std::thread.
find_package(Threads REQUIRED)
target_link_libraries(cdecom_core PUBLIC Threads::Threads)
