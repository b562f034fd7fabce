# One GoogleTest file per unit under test. Label "fast" runs in CI; "long" is for validation runs.
include(GoogleTest)

# MPI_MAIN: the test needs MPI started (Trilinos, through deal.II): it gets tests/mpi_main.cc.
function(floe_test name)
  cmake_parse_arguments(T "MPI_MAIN" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL fast)
  endif()
  if(T_MPI_MAIN)
    add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/mpi_main.cc)
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest)
  else()
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(dem)
add_subdirectory(structure)
add_subdirectory(coupling)
add_subdirectory(cases)
