fp_test(test_tracking SOURCES test_webcast_telemetry.cpp LIBS fp_tracking)
