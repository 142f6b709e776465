# The ground-truth oracle (design note §5) and `cdecom validate`.
set(_gt_defs CDECOM_SCENE_DIR="${PROJECT_SOURCE_DIR}/datasets/scenes")
cdecom_add_test(test_oracle SOURCES test_oracle.cpp LIBS cdecom::groundtruth)
cdecom_add_test(test_oracle_cross_check SOURCES test_oracle_cross_check.cpp LIBS cdecom::groundtruth)
target_compile_definitions(test_oracle_cross_check PRIVATE CDECOM_SCENE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/datasets/scenes")
cdecom_add_test(test_validation_run SOURCES test_validation_run.cpp LIBS cdecom::groundtruth cdecom::methods)
target_compile_definitions(test_validation_run PRIVATE ${_gt_defs})
cdecom_add_test(test_validate_cli SOURCES test_validate_cli.cpp LIBS cdecom::io)
target_compile_definitions(test_validate_cli PRIVATE ${_gt_defs})
target_include_directories(test_validate_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
add_dependencies(test_validate_cli cdecom)
# Motions: the motion ground truth, and certified exact checked against it.
cdecom_add_test(test_motion_oracle SOURCES test_motion_oracle.cpp LIBS cdecom::groundtruth)
# Self-collision: the oracle and the exact self query against it.
cdecom_add_test(test_self_oracle SOURCES test_self_oracle.cpp LIBS cdecom::groundtruth)
cdecom_add_test(test_validate_self_cli SOURCES test_validate_self_cli.cpp LIBS cdecom::io)
target_compile_definitions(test_validate_self_cli PRIVATE ${_gt_defs})
target_include_directories(test_validate_self_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
add_dependencies(test_validate_self_cli cdecom)
