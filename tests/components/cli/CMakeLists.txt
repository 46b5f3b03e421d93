ariadne_add_gtest(cli_test.cpp LIBS ariadne_process_harness LABELS unit)
add_dependencies(test_cli_cli_test ariadne)
target_compile_definitions(test_cli_cli_test PRIVATE ARIADNE_TEST_VERSION="${PROJECT_VERSION}")
