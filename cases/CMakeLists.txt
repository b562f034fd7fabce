# The executable users run. Only cases/ speaks to deal.II's ParameterHandler.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
add_executable(floe floe.cc scene.cc)
target_include_directories(floe PRIVATE ${DEAL_II_INCLUDE_DIRS})
target_link_libraries(floe PRIVATE floe_coupling floe_dem_vtk ${DEAL_II_LIBRARIES_RELEASE})
