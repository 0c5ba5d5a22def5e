find_package(Threads REQUIRED)
fp_test(test_dispersions
  SOURCES test_stream.cpp test_distributions.cpp test_noise_profile.cpp test_perturbations.cpp
  LIBS fp_dispersions Threads::Threads)
