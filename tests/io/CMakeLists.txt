cdecom_add_test(test_mesh_loader SOURCES test_mesh_loader.cpp LIBS cdecom::io assimp::assimp)
cdecom_add_test(test_arm_and_configs SOURCES test_arm_and_configs.cpp LIBS cdecom::io)
cdecom_add_test(test_cli SOURCES test_cli.cpp LIBS cdecom::io)
add_dependencies(test_cli cdecom)
