# bullet-gimpact:N. Bullet's double-precision build through pkg-config (its CMake config is broken);
# PkgConfig::BULLET carries -DBT_USE_DOUBLE_PRECISION, which every user of its headers needs.
target_sources(cdecom_methods PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/bullet_gimpact_method.cpp)
target_link_libraries(cdecom_methods PRIVATE PkgConfig::BULLET)
