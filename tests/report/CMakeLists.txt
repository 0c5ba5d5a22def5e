# The HTML report end to end, rendered by headless Chromium; the plotting helpers' unit tests.
add_test(NAME report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh $<TARGET_FILE:footprint> ${CMAKE_SOURCE_DIR})
set_tests_properties(report PROPERTIES TIMEOUT 300)
