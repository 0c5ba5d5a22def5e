add_library(fp_mass STATIC
  mass_properties.cpp
  axisymmetric.cpp
  propellant.cpp
  moment_polynomial.cpp
  fin.cpp
  assembly.cpp
  strap_on.cpp)
target_include_directories(fp_mass PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(fp_mass PUBLIC Eigen3::Eigen)
