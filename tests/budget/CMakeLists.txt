add_executable(budget_tests budget_test.cpp)
target_link_libraries(budget_tests PRIVATE bdda_budget bdda_warnings GTest::gtest_main)
gtest_discover_tests(budget_tests PROPERTIES LABELS budget)
