# Google Benchmark targets (PARALLAX_BENCHMARKS). They print a table and, with
# --benchmark_out=FILE.json --benchmark_out_format=json, write JSON; timings belong here,
# never in unit tests.
find_package(benchmark REQUIRED)
add_executable(parallax_predictor_bench predictor_bench.cpp)
target_compile_definitions(parallax_predictor_bench PRIVATE PARALLAX_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
target_link_libraries(parallax_predictor_bench PRIVATE parallax_tracking benchmark::benchmark)
