fp_test(test_earth SOURCES test_ellipsoid.cpp test_geodetic_point.cpp LIBS fp_earth)
