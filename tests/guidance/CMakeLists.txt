fp_test(test_guidance SOURCES test_conic.cpp test_upfg.cpp test_upfg_allocation.cpp LIBS fp_guidance)
