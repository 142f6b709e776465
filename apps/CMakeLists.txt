# The `cdecom` command-line program (build/bin/cdecom).
add_executable(cdecom cdecom/main.cpp cdecom/options.cpp cdecom/mesh_info.cpp cdecom/check.cpp
  cdecom/check_motion.cpp cdecom/plan.cpp)
# cdecom validate (the ground-truth comparison) adds its sources and the oracle library here.
include(${CMAKE_CURRENT_SOURCE_DIR}/validate.cmake)
target_link_libraries(cdecom PRIVATE cdecom::planning cdecom::methods cdecom::io cdecom::core)
target_compile_definitions(cdecom PRIVATE CDECOM_VERSION="${PROJECT_VERSION}")
cdecom_warnings(cdecom)
install(TARGETS cdecom RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
