# Radio links between the vehicle and the range: path loss, look angles, antenna patterns,
# Earth blockage, the link budget (the thesis's purpose for the attitude, its Ch. 1).
add_library(fp_link STATIC antenna_pattern.cpp command_watch.cpp coverage.cpp geometry.cpp link_budget.cpp look_angles.cpp link_system.cpp relay.cpp)
target_include_directories(fp_link PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(fp_link PUBLIC fp_earth fp_frames Eigen3::Eigen PRIVATE PkgConfig::GEOGRAPHICLIB)
