add_library(ariadne_test_support STATIC TestPaths.cpp)
target_include_directories(ariadne_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(ariadne_test_support PUBLIC Eigen3::Eigen GTest::gtest)
target_compile_definitions(ariadne_test_support PRIVATE
  ARIADNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARIADNE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  ARIADNE_SHARED_DIR="${ARIADNE_SHARED_DIR}")
ariadne_set_target_options(ariadne_test_support)
