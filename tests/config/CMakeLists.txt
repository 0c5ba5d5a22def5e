fp_test(test_config SOURCES test_mission_config.cpp test_launch_config.cpp test_dispersion_config.cpp LIBS fp_config)
