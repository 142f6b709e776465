# Tests of the exact distance kernel (design note §2, §4.1–4.3, §6): Bernstein roots, point
# distances, sub-arc–triangle distance.
cdecom_add_test(test_point_distances SOURCES test_point_distances.cpp LIBS cdecom::core)
cdecom_add_test(test_bernstein SOURCES test_bernstein.cpp LIBS cdecom::core)
cdecom_add_test(test_subarc_triangle SOURCES test_subarc_triangle.cpp LIBS cdecom::core)
cdecom_add_test(test_subarc_subarc SOURCES test_subarc_subarc.cpp LIBS cdecom::core)
