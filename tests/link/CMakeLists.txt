fp_test(test_link SOURCES test_link_budget.cpp test_antenna_pattern.cpp test_coverage.cpp LIBS fp_link)
