# Planning benchmarks: bench programs that print markdown tables (docs/benchmarks.md, "Planning").
# They reuse the test-side fixtures (maps in code, the simple straight-segment reachability check).
foreach(name plan_bench exploration_ablation)
  add_executable(bench_planning_${name} ${name}.cpp)
  target_include_directories(bench_planning_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/planning)
  target_link_libraries(bench_planning_${name} PRIVATE ariadne::planning)
  ariadne_set_target_options(bench_planning_${name})
endforeach()
