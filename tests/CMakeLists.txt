include(GoogleTest)

# cdecom_add_test(NAME SOURCES... LIBS libs...): one GoogleTest binary, each TEST a CTest test.
function(cdecom_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    CDECOM_DATASET_CACHE="${CDECOM_DATASET_CACHE}"
    CDECOM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CDECOM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  cdecom_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY CDECOM_TEST_BINARIES ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(paper)
if(NOT CDECOM_CORE_ONLY)
  add_subdirectory(io)
  add_subdirectory(baselines)
  add_subdirectory(groundtruth)
  add_subdirectory(report)
  add_subdirectory(harness)
  add_subdirectory(planning)
  add_subdirectory(slurm)   # label slurm: a one-node cluster of this machine (skipped where none starts)
endif()

# find_package(cdecom) after cmake --install gives a working cdecom::core.
add_test(NAME Install.FindPackageAndLinkCore
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# The Python module's pytest suite (tests/python), when the module is built.
if(TARGET cdecom_python)
  add_subdirectory(python)
endif()

# The sanitizer job (.ci/run) builds only what the tests run: every test binary and the program.
# It skips the tests labelled slow (the benchmark pipeline: smoke run, kill and restart), report
# (LaTeX) and install (links an uninstrumented consumer against the instrumented core).
set_tests_properties(Install.FindPackageAndLinkCore PROPERTIES LABELS install)
get_property(_cdecom_test_binaries GLOBAL PROPERTY CDECOM_TEST_BINARIES)
add_custom_target(cdecom_test_binaries DEPENDS ${_cdecom_test_binaries})
if(TARGET cdecom)
  add_dependencies(cdecom_test_binaries cdecom)
endif()
# The planning tests (label planning) run these programs.
if(TARGET bench_planning)
  add_dependencies(cdecom_test_binaries bench_planning make_planning_problems)
endif()
