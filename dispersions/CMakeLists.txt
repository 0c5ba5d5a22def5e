# Random streams, distributions, and perturbations of the mission's value types (thrust curves,
# wind profiles). Links the engine's value types, never the scenarios or the tools.
add_library(fp_dispersions STATIC
  stream.cpp
  gaussian.cpp
  distributions.cpp
  dispersion.cpp
  noise_profile.cpp
  thrust_perturbation.cpp
  wind_perturbation.cpp)
target_include_directories(fp_dispersions PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fp_dispersions PUBLIC fp_propulsion fp_atmosphere fp_mission)
