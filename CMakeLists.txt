cmake_minimum_required(VERSION 3.20)
project(footprint VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra -Wpedantic)


# ccache speeds rebuilds when it is installed; FOOTPRINT_CCACHE=OFF, or a launcher given on the
# command line (-DCMAKE_CXX_COMPILER_LAUNCHER=..., empty for none), takes precedence.
option(FOOTPRINT_CCACHE "use ccache as the compiler launcher when it is installed" ON)
find_program(CCACHE_PROGRAM ccache)
if(FOOTPRINT_CCACHE AND CCACHE_PROGRAM AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# tools/check-sanitizers.sh builds with -DFOOTPRINT_SANITIZE=ON: AddressSanitizer and
# UndefinedBehaviorSanitizer, every undefined-behaviour report an error.
option(FOOTPRINT_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FOOTPRINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(TBB REQUIRED CONFIG)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(Catch2 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

# The project's data (gravity models, telemetry, population; data/README.md), read by tests.
set(FOOTPRINT_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "data directory")

add_subdirectory(engine)
add_subdirectory(dispersions)
add_subdirectory(scenarios)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
