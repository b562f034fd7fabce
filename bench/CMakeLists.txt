# The throughput benchmark of the DEM (particle-steps per second, memory per particle).
add_executable(floe-bench floe_bench.cc)
target_link_libraries(floe-bench PRIVATE floe_dem)

# The flexible structure's step alone (bench/structure_bench.cc).
add_executable(floe-structure-bench structure_bench.cc)
target_link_libraries(floe-structure-bench PRIVATE floe_structure)
