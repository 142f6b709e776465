# cdecom_groundtruth: the dense CGAL oracle of design note §5, the independent surface-sampling
# cross-check, and the configuration sets (random, near-contact) used by `cdecom validate`.
# Validation only: nothing in core or the methods depends on it. CGAL stays in src/oracle.cpp.
find_package(Threads REQUIRED)
add_library(cdecom_groundtruth src/oracle.cpp src/cross_check.cpp src/configuration_sets.cpp
  src/motion_oracle.cpp src/motion_sets.cpp src/self_oracle.cpp)
add_library(cdecom::groundtruth ALIAS cdecom_groundtruth)
target_include_directories(cdecom_groundtruth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cdecom_groundtruth PUBLIC cdecom::io cdecom::core PRIVATE CGAL::CGAL Threads::Threads)
cdecom_warnings(cdecom_groundtruth)
