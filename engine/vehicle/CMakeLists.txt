add_library(fp_vehicle STATIC failure.cpp launch_setup.cpp vehicle_mode.cpp vehicle_system.cpp aero_body.cpp vehicle_events.cpp vehicle_guidance.cpp vehicle_flight.cpp command_link.cpp)
target_include_directories(fp_vehicle PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(fp_vehicle PUBLIC fp_link fp_mission fp_mass fp_aero fp_propulsion fp_control fp_guidance)
# GCC 12 false positives inside odeint + Eigen at -O2 (TOOLCHAIN.md), silenced on this file only.
set_source_files_properties(vehicle_flight.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-uninitialized")
