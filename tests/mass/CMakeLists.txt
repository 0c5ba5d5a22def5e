fp_test(test_mass
  SOURCES
    test_primitives.cpp
    test_derivatives.cpp
    test_assembly.cpp
    test_burn.cpp
    test_moment_polynomial.cpp
    ../support/allocation_counter.cpp
  LIBS fp_mass)
