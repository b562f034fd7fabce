cmake_minimum_required(VERSION 3.18)
project(floe VERSION 0.3.0 LANGUAGES CXX)

# Sea ice breaking against offshore structures: a bonded-particle DEM (dem/) coupled to a
# deal.II structural model (structure/). dem/ builds and tests without deal.II.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOE_NATIVE "Optimise for the build machine's processor (-march=native)" ON)
option(FLOE_TESTS "Build the GoogleTest suite" ON)
option(FLOE_VTK "Write particle and mesh output through VTK" ON)
option(FLOE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only), the whole build instrumented" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Nothing reads errno after a math function: without it, sqrt is one instruction and loops that
# take square roots vectorise (the values are the same).
add_compile_options(-fno-math-errno)
if(FLOE_NATIVE)
  add_compile_options(-march=native)
endif()
if(FLOE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer, and address and undefined-behaviour checks that stop at the first
  # report, in every library the targets link.
  add_compile_options(-g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
if(FLOE_VTK)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
endif()

add_subdirectory(dem)
add_subdirectory(structure)
add_subdirectory(coupling)
add_subdirectory(cases)
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(FLOE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FLOE_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
