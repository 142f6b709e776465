# Google Benchmark binaries (build/bin/bench_*), JSON with --benchmark_format=json.
add_executable(bench_exact bench_exact.cpp)
target_link_libraries(bench_exact PRIVATE cdecom::io cdecom::core benchmark::benchmark)
target_compile_definitions(bench_exact PRIVATE CDECOM_DATASETS="${PROJECT_SOURCE_DIR}/datasets")
cdecom_warnings(bench_exact)
