# The planning layer (planning/) and `cdecom plan`.
cdecom_add_test(test_planning SOURCES test_planning.cpp LIBS cdecom::planning)
target_compile_definitions(test_planning PRIVATE CDECOM_DATASETS="${PROJECT_SOURCE_DIR}/datasets")
cdecom_add_test(test_plan_cli SOURCES test_plan_cli.cpp LIBS cdecom::io)
target_include_directories(test_plan_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_compile_definitions(test_plan_cli PRIVATE CDECOM_DATASETS="${PROJECT_SOURCE_DIR}/datasets")
add_dependencies(test_plan_cli cdecom)
# The planning benchmark at smoke size through run_planning.py (a few seconds).
add_test(NAME Planning.SmokeBenchmark
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_planning.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Planning.SmokeBenchmark PROPERTIES TIMEOUT 300 LABELS planning)
# The stored problems are the seeded generator's output with this build.
add_test(NAME Planning.ProblemsReproduce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/problems_reproduce.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Planning.ProblemsReproduce PROPERTIES TIMEOUT 600 LABELS planning)
