# Map building: slice -> labelled polygon of one 181 x 256 scan, and the union of two 10 000-edge
# maps. The synthetic scenes come from the mapping tests' scene generator.
add_executable(bench_mapping mapping_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/common/mapping/SyntheticScene.cpp)
target_include_directories(bench_mapping PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/mapping)
target_link_libraries(bench_mapping PRIVATE ariadne::mapping benchmark::benchmark)
ariadne_set_target_options(bench_mapping)
