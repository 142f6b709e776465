# ode-opcode:N. The test checks ODE's build configuration itself, so it links ODE too.
cdecom_add_test(test_ode_method SOURCES test_ode_method.cpp LIBS cdecom::methods PkgConfig::ODE)
target_include_directories(test_ode_method PRIVATE ${PROJECT_SOURCE_DIR}/baselines/src)
