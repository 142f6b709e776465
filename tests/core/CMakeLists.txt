cdecom_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS cdecom::core)
cdecom_add_test(test_mesh SOURCES test_mesh.cpp LIBS cdecom::core)
