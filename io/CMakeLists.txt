# cdecom_io: mesh loading (double-precision OBJ/OFF/PLY/ASCII STL readers, assimp for the rest), arm descriptions (JSON), configuration tables (CSV), atomic
# result files. Depends on the core; the core never depends on it.
add_library(cdecom_io
  src/mesh_loader.cpp src/arm_description.cpp src/configuration_table.cpp src/atomic_file.cpp
  src/scene.cpp src/random_configurations.cpp src/mesh_reader_double.cpp src/triangulate_polygon.cpp)
add_library(cdecom::io ALIAS cdecom_io)
target_include_directories(cdecom_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cdecom_io PUBLIC cdecom::core PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
cdecom_warnings(cdecom_io)
