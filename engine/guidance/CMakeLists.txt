add_library(fp_guidance STATIC conic.cpp upfg.cpp target.cpp)
target_include_directories(fp_guidance PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(fp_guidance PUBLIC Eigen3::Eigen)
