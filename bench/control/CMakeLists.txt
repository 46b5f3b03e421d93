add_executable(bench_control rollout_bench.cpp)
target_link_libraries(bench_control PRIVATE ariadne::control benchmark::benchmark benchmark::benchmark_main)
ariadne_set_target_options(bench_control)
