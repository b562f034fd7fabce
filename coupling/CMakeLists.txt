# The coupling: the only code that knows both the DEM and the structure.
add_library(floe_coupling aitken_relaxation.cc co_simulation.cc coupling_parameters.cc coupling_stability.cc interface_energy.cc surface_map.cc structure_wall.cc)
target_include_directories(floe_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(floe_coupling PUBLIC floe_dem floe_structure)
