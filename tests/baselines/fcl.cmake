# The FCL baselines (fcl-mesh:N, fcl-capsules:K) against the exact method.
cdecom_add_test(test_fcl_methods SOURCES test_fcl_methods.cpp LIBS cdecom::methods)
