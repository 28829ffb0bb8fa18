# Google Benchmark target for the hot loop (force kernel, neighbour rebuild, integrator step).
# Never part of ctest: run build/tests/bench/gs_bench.
add_executable(gs_bench bench_engine.cpp)
target_link_libraries(gs_bench PRIVATE gs_engine benchmark::benchmark)
