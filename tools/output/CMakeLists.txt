# HDF5 output. The physics never links this library.
add_library(fp_output STATIC h5_helpers.cpp trajectory_file.cpp vehicle_file.cpp campaign_file.cpp
  campaign_merge.cpp campaign_histories.cpp h5_table.cpp table_merge.cpp
  h5_arrays.cpp h5_errors.cpp campaign_results_reader.cpp journal_agreement.cpp analysis_file.cpp analysis_tables.cpp analysis_file_read.cpp)
target_include_directories(fp_output PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(fp_output PUBLIC fp_mission fp_vehicle fp_scenarios fp_assessment HDF5::HDF5)
