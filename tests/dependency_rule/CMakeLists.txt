# The one dependency rule (nothing under common/ includes or links Fast DDS or generated IDL types),
# checked on the sources. The link graph is checked at configure time (cmake/AriadneOptions.cmake).
add_test(NAME dependency_rule.self_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dependency_rule.sh --self-test)
add_test(NAME dependency_rule.common
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dependency_rule.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(dependency_rule.self_test dependency_rule.common PROPERTIES LABELS unit)
