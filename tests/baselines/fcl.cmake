# The FCL baselines (fcl-mesh:N, fcl-capsules:K, fcl-octree:R:K) against the exact method.
cdecom_add_test(test_fcl_methods SOURCES test_fcl_methods.cpp LIBS cdecom::methods)
cdecom_add_test(test_fcl_octree SOURCES test_fcl_octree.cpp LIBS cdecom::methods)
cdecom_add_test(test_self_baselines SOURCES test_self_baselines.cpp LIBS cdecom::methods)
