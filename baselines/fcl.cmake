# The FCL baselines (fcl-mesh:N, fcl-capsules:K, fcl-octree:R:K). Linked through FCL's imported target `fcl`, which
# brings its headers (and Eigen's, libccd's) in as SYSTEM includes; not fcl.pc, which forces C++11.
target_sources(cdecom_methods PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/fcl_mesh_method.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/fcl_capsules_method.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/fcl_octree_method.cpp)
# fcl-octree:R:K also builds the occupancy map itself (octomap::OcTree), so it links OctoMap directly.
find_package(octomap REQUIRED)
target_include_directories(cdecom_methods SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(cdecom_methods PRIVATE fcl ${OCTOMAP_LIBRARIES})
# Debian's libfcl is built as C++11, where Eigen gives its aligned classes (FCL's BV nodes) their
# own operator new/delete (aligned malloc/free); in C++17 Eigen drops them for aligned new. A
# BVHModel copied inside libfcl (its AABB/RSS collide does) and destroyed by code instantiated here
# would then free malloc'd memory with operator delete[] (ASan: alloc-dealloc-mismatch): compile
# the FCL translation units with libfcl's convention.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/src/fcl_mesh_method.cpp
                            ${CMAKE_CURRENT_LIST_DIR}/src/fcl_capsules_method.cpp
                            ${CMAKE_CURRENT_LIST_DIR}/src/fcl_octree_method.cpp
                            PROPERTIES COMPILE_DEFINITIONS EIGEN_HAS_CXX17_OVERALIGN=0)
