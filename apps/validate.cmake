# cdecom validate: the methods against the ground-truth oracle (groundtruth/, design note §5).
target_sources(cdecom PRIVATE cdecom/validate.cpp cdecom/validate_self.cpp)
target_link_libraries(cdecom PRIVATE cdecom::groundtruth nlohmann_json::nlohmann_json)
target_compile_definitions(cdecom PRIVATE CDECOM_SCENE_DIR="${PROJECT_SOURCE_DIR}/datasets/scenes"
                                          CDECOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          CDECOM_CGAL_VERSION="${CGAL_VERSION}")
