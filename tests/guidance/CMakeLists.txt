fp_test(test_guidance SOURCES test_conic.cpp test_upfg.cpp test_upfg_allocation.cpp ../support/allocation_counter.cpp LIBS fp_guidance)
