# The FCL baselines (fcl-mesh:N, fcl-capsules:K). Linked through FCL's imported target `fcl`, which
# brings its headers (and Eigen's, libccd's) in as SYSTEM includes; not fcl.pc, which forces C++11.
target_sources(cdecom_methods PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/fcl_mesh_method.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/fcl_capsules_method.cpp)
target_link_libraries(cdecom_methods PRIVATE fcl)
