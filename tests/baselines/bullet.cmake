# bullet-gimpact:N. The test reads the shapes' margins, so it sees the method's private header and
# Bullet's (with BT_USE_DOUBLE_PRECISION from PkgConfig::BULLET).
cdecom_add_test(test_bullet_method SOURCES test_bullet_method.cpp LIBS cdecom::methods PkgConfig::BULLET)
target_include_directories(test_bullet_method PRIVATE ${PROJECT_SOURCE_DIR}/baselines/src)
