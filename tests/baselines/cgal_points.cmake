# cgal-points:N. The test calls the samplers and reads the covering radii from the method's header.
cdecom_add_test(test_cgal_points_method SOURCES test_cgal_points_method.cpp LIBS cdecom::methods)
target_include_directories(test_cgal_points_method PRIVATE ${PROJECT_SOURCE_DIR}/baselines/src)
