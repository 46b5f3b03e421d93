# bench_registration: our ICP on the real pairs and simulated scan-to-map, timed on one core;
# exports the same downsampled inputs for open3d_icp.py (run both with run_benchmark.sh).
add_executable(bench_registration bench_registration.cpp
  ${PROJECT_SOURCE_DIR}/tests/common/registration/SyntheticScene.cpp)
target_include_directories(bench_registration PRIVATE ${PROJECT_SOURCE_DIR}/tests/common/registration)
target_link_libraries(bench_registration PRIVATE ariadne::registration ariadne::io nlohmann_json::nlohmann_json)
target_compile_definitions(bench_registration PRIVATE ARIADNE_SHARED_DIR="${ARIADNE_SHARED_DIR}")
ariadne_set_target_options(bench_registration)
