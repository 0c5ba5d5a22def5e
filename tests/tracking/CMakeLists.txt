fp_test(test_tracking SOURCES test_webcast_telemetry.cpp test_tracking_csv.cpp LIBS fp_tracking)
