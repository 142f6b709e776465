# One CTest test per pytest file, run with Debian's /usr/bin/python3 on the module just built
# (PYTHONPATH=build/python). A file that collects no test makes pytest exit 5, which fails here.
file(GLOB CDECOM_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${CDECOM_PYTEST_FILES})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME Python.${stem}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR} ${file})
  set_tests_properties(Python.${stem} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CDECOM_SOURCE_DIR=${PROJECT_SOURCE_DIR};CDECOM_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};CDECOM_BUILD_DIR=${PROJECT_BINARY_DIR}"
    LABELS python)
endforeach()

# cmake --install gives an importable package.
add_test(NAME Python.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_import.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Python.install PROPERTIES LABELS python)
