# Benchmarks (Google Benchmark); scripts/bench runs them and prints medians.
find_package(benchmark REQUIRED)
add_executable(porebed_bench_direct bench_direct.cpp)
target_link_libraries(porebed_bench_direct PRIVATE porebed benchmark::benchmark)
add_executable(porebed_bench_rem rem_figures.cpp)
target_link_libraries(porebed_bench_rem PRIVATE porebed)
add_executable(porebed_bench_ptm ptm_figures.cpp)
target_link_libraries(porebed_bench_ptm PRIVATE porebed)
