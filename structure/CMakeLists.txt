# The structure: the cone and shaft in deal.II (mesh, elastic model, time integration, modes, the
# rigid variant). Only the .cc files here include deal.II; structure_model.h speaks Eigen, so that
# the coupling and the cases compile without deal.II's headers where they need not.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
add_library(floe_structure
  cone_geometry.cc structure_parameters.cc shell_mesh.cc surface.cc elastic_model.cc newmark.cc
  modal.cc sparse_cholesky.cc structure_model.cc)
target_include_directories(floe_structure PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(floe_structure SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
# CHOLMOD (SuiteSparse) factorizes the structure's matrices, through Eigen's CholmodSupport.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(floe_structure SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(floe_structure PUBLIC Eigen3::Eigen ${DEAL_II_LIBRARIES_RELEASE} PRIVATE ${CHOLMOD_LIBRARY})
