# The benchmark pipeline at smoke size: shards, merge, tables, plots, and the output check.
add_test(NAME Harness.SmokePipeline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_pipeline.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Harness.SmokePipeline PROPERTIES TIMEOUT 300)
# The motion benchmark at smoke size through its table script.
add_test(NAME Harness.SmokeMotion
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_motion.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Harness.SmokeMotion PROPERTIES TIMEOUT 300 LABELS slow)

# Fault tolerance (issue 16): the smoke pipeline killed (SIGTERM/SIGKILL) and restarted gives the
# uninterrupted run's tables; no half-written file. Labelled slow: the sanitizer job skips it.
add_test(NAME Harness.KillAndRestart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Harness.KillAndRestart PROPERTIES TIMEOUT 900 LABELS slow)
set_tests_properties(Harness.SmokePipeline PROPERTIES LABELS slow)
