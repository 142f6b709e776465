# ode-opcode:N: Debian's ODE (double precision, OPCODE trimesh collider) through pkg-config.
target_sources(cdecom_methods PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/ode_opcode_method.cpp)
target_link_libraries(cdecom_methods PRIVATE PkgConfig::ODE)
