# Range-safety assessment of a campaign's results: classifies and weights the impacts, groups
# them and calls fp_analysis's kernels. Plain values in and out (no HDF5, no YAML).
add_library(fp_assessment STATIC assess.cpp classify.cpp footprints.cpp grids.cpp risk.cpp weights.cpp estimates.cpp fts.cpp command_link.cpp hazard_areas.cpp)
target_include_directories(fp_assessment PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(fp_assessment PUBLIC fp_analysis PRIVATE TBB::tbb)
