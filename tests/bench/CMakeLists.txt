# Google Benchmark programs; not part of ctest (timings on a shared 2-core machine are
# measurements, not pass/fail checks). Run: build/release/tests/bench/puttkin_bench_readers
find_package(benchmark REQUIRED)
add_executable(puttkin_bench_readers bench_readers.cpp)
target_include_directories(puttkin_bench_readers PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_bench_readers PRIVATE puttkin_core benchmark::benchmark
                      benchmark::benchmark_main)

add_executable(puttkin_bench_pipelines bench_pipelines.cpp)
target_include_directories(puttkin_bench_pipelines PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(puttkin_bench_pipelines PRIVATE
  PUTTKIN_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(puttkin_bench_pipelines PRIVATE puttkin_core Ceres::ceres benchmark::benchmark
                      benchmark::benchmark_main)
