fp_test(test_export SOURCES test_export.cpp LIBS fp_export fp_assessment fp_output)
