fp_test(test_vehicle SOURCES test_thesis_case.cpp test_vehicle_physics.cpp test_point_c1.cpp test_failures.cpp test_ascent.cpp test_dispersion_hooks.cpp LIBS fp_config fp_vehicle)
