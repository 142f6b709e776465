# Google Benchmark binaries (build/bin/bench_*), JSON with --benchmark_format=json.
add_executable(bench_exact bench_exact.cpp)
target_link_libraries(bench_exact PRIVATE cdecom_harness cdecom::io cdecom::core benchmark::benchmark)
target_compile_definitions(bench_exact PRIVATE CDECOM_DATASETS="${PROJECT_SOURCE_DIR}/datasets")
cdecom_warnings(bench_exact)

# The harness: every method on the same configurations (Tables I-IV, sweeps, object scaling), and
# its helper tool (paper configuration search, geometry export for the renders).
add_library(cdecom_harness STATIC harness.cpp)
target_link_libraries(cdecom_harness PUBLIC cdecom::io cdecom::core)
target_compile_definitions(cdecom_harness PRIVATE CDECOM_DATASETS="${PROJECT_SOURCE_DIR}/datasets")
cdecom_warnings(cdecom_harness)

# decimate.cpp is the one CGAL translation unit of the harness (surface-mesh simplification of the
# 69k bunny for the object-resolution sweep).
add_executable(bench_methods bench_methods.cpp decimate.cpp)
target_link_libraries(bench_methods PRIVATE cdecom_harness cdecom::methods cdecom::groundtruth benchmark::benchmark
                                            CGAL::CGAL)
cdecom_warnings(bench_methods)

add_executable(bench_tool bench_tool.cpp)
target_link_libraries(bench_tool PRIVATE cdecom_harness cdecom::methods)
cdecom_warnings(bench_tool)

# Motion checks (certified and discrete) against the motion ground truth: bench_motion.cpp.
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE cdecom_harness cdecom::methods cdecom::groundtruth)
cdecom_warnings(bench_motion)

# Callgrind driver: a fixed number of bench_exact's queries in one function (instruction counts and
# kernel calls per query, scripts/make_core_performance.py).
add_executable(core_counts core_counts.cpp)
target_link_libraries(core_counts PRIVATE cdecom_harness cdecom::io cdecom::core)
cdecom_warnings(core_counts)
# The planning benchmark (OMPL, planning/): one experiment per process, driven by scripts/run_planning.py.
add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE cdecom::planning)
cdecom_warnings(bench_planning)
