# libFuzzer targets for the readers of what users give (FLOE_FUZZ=ON, clang only): the STL reader
# and the scene reader with its overrides. scripts/fuzz builds and runs them from the seeds in
# corpus/; inputs that once crashed a reader are kept as regression tests in tests/.
# The STL reader is one file of dem/ with Eigen: built here alone, so that its target builds in
# seconds.
add_executable(floe-fuzz-stl stl_reader_fuzzer.cc ${PROJECT_SOURCE_DIR}/dem/wall/stl_reader.cc)
target_include_directories(floe-fuzz-stl PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(floe-fuzz-stl PRIVATE Eigen3::Eigen)
target_link_options(floe-fuzz-stl PRIVATE -fsanitize=fuzzer)

add_executable(floe-fuzz-scene scene_reader_fuzzer.cc)
target_link_libraries(floe-fuzz-scene PRIVATE floe_cases)
target_link_options(floe-fuzz-scene PRIVATE -fsanitize=fuzzer)
