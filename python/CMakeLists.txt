# The Python module `cdecom` (architecture.md "Layout": python/ wraps core, io and the methods).
# Built into build/python/cdecom/ (the package: __init__.py beside the compiled _cdecom), so
# PYTHONPATH=build/python /usr/bin/python3 -c "import cdecom" works straight after the build.
# NO_EXTRAS: no link-time optimisation (the core comes in as ordinary static libraries anyway) and
# no stripping, so the module builds like every other target.
pybind11_add_module(cdecom_python MODULE NO_EXTRAS
  src/module.cpp src/convert.cpp src/bind_objects.cpp src/bind_queries.cpp)
target_link_libraries(cdecom_python PRIVATE cdecom::methods cdecom::io cdecom::core nlohmann_json::nlohmann_json)
set(CDECOM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/cdecom)
set_target_properties(cdecom_python PROPERTIES
  OUTPUT_NAME _cdecom
  LIBRARY_OUTPUT_DIRECTORY ${CDECOM_PYTHON_PACKAGE_DIR})
cdecom_warnings(cdecom_python)
# The static libraries the module links must be position independent (core already is).
set_target_properties(cdecom_io cdecom_methods PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python part of the package, copied beside the extension at build time.
add_custom_command(TARGET cdecom_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/cdecom/__init__.py
          ${CDECOM_PYTHON_PACKAGE_DIR}/__init__.py
  COMMENT "cdecom Python package in ${CDECOM_PYTHON_PACKAGE_DIR}")

# cmake --install: into Debian's site-packages layout under the prefix (lib/python3/dist-packages).
set(CDECOM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the cdecom package, relative to the prefix")
install(TARGETS cdecom_python LIBRARY DESTINATION ${CDECOM_PYTHON_INSTALL_DIR}/cdecom)
install(FILES cdecom/__init__.py DESTINATION ${CDECOM_PYTHON_INSTALL_DIR}/cdecom)
