# Scanner simulation speed: prints a markdown table (docs/benchmarks.md, "Scanner simulation").
add_executable(bench_laser_sim laser_sim_bench.cpp)
target_link_libraries(bench_laser_sim PRIVATE ariadne::laser_sim ariadne::world)
ariadne_set_target_options(bench_laser_sim)
