# A real one-node Slurm cluster (needs root and slurm-wlm + munge; skipped otherwise).
add_test(NAME slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh $<TARGET_FILE:footprint> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_cluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
fp_test(test_cluster_scripts SOURCES test_cluster_scripts.cpp ${CMAKE_SOURCE_DIR}/tools/cli/cluster_scripts.cpp)
target_include_directories(test_cluster_scripts PRIVATE ${CMAKE_SOURCE_DIR}/tools)
