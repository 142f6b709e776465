# cgal-points:N. CGAL::CGAL brings -frounding-math; the Kd-tree lives in one translation unit
# because CGAL headers compile slowly.
target_sources(cdecom_methods PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cgal_points_method.cpp)
target_link_libraries(cdecom_methods PRIVATE CGAL::CGAL)
