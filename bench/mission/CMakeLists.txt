# The mission benchmark: every shipped world x every planner x seeds, a markdown table
# (docs/benchmarks.md, "Mission").
add_executable(bench_mission_explore explore_bench.cpp)
target_link_libraries(bench_mission_explore PRIVATE ariadne::mission ariadne::world)
target_compile_definitions(bench_mission_explore PRIVATE
  ARIADNE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/deploy/worlds")
ariadne_set_target_options(bench_mission_explore)
