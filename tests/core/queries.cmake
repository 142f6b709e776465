# Whole-arm queries: point–solid, wedge clipping, BVH, arm–mesh queries and batches.
cdecom_add_test(test_point_solid SOURCES test_point_solid.cpp LIBS cdecom::core)
cdecom_add_test(test_wedge_clip SOURCES test_wedge_clip.cpp LIBS cdecom::core)
cdecom_add_test(test_arm_mesh SOURCES test_arm_mesh.cpp LIBS cdecom::core)
cdecom_add_test(test_bvh SOURCES test_bvh.cpp LIBS cdecom::core)
cdecom_add_test(test_arc_circle SOURCES test_arc_circle.cpp LIBS cdecom::core)
cdecom_add_test(test_batch SOURCES test_batch.cpp LIBS cdecom::core)
# The parallel loop itself (an internal header of the core) is tested beside the batches.
target_include_directories(test_batch PRIVATE ${PROJECT_SOURCE_DIR}/core/src/query)
cdecom_add_test(test_clearance_above SOURCES test_clearance_above.cpp LIBS cdecom::core)
cdecom_add_test(test_distance_hint SOURCES test_distance_hint.cpp LIBS cdecom::core)
