# bullet-gimpact:N. The test reads the shapes' margins, so it sees the method's private header and
# Bullet's (with BT_USE_DOUBLE_PRECISION from PkgConfig::BULLET).
cdecom_add_test(test_bullet_method SOURCES test_bullet_method.cpp LIBS cdecom::methods PkgConfig::BULLET)
target_include_directories(test_bullet_method PRIVATE ${PROJECT_SOURCE_DIR}/baselines/src)
# The refit variants of every tessellated family (it reads Bullet's quantization fallback count).
cdecom_add_test(test_refit SOURCES test_refit.cpp LIBS cdecom::methods PkgConfig::BULLET)
target_include_directories(test_refit PRIVATE ${PROJECT_SOURCE_DIR}/baselines/src)
