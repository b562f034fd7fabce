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

if(FLOE_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
