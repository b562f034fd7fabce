# The executable users run, and the library of what it does (scenes, parameters, the run loop
# and its monitors), which the tests link. Only cases/ speaks to deal.II's ParameterHandler.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
find_package(nlohmann_json 3.9 REQUIRED)
file(GLOB FLOE_CASES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/parameters/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/monitors/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/bending/*.cc)
list(FILTER FLOE_CASES_SOURCES EXCLUDE REGEX "/main\\.cc$")
add_library(floe_cases ${FLOE_CASES_SOURCES})
target_include_directories(floe_cases PUBLIC ${PROJECT_SOURCE_DIR} ${DEAL_II_INCLUDE_DIRS})
target_compile_definitions(floe_cases PRIVATE FLOE_VERSION="${PROJECT_VERSION}")
target_link_libraries(floe_cases PUBLIC floe_coupling floe_dem_vtk nlohmann_json::nlohmann_json
                      ${DEAL_II_LIBRARIES_RELEASE})

add_executable(floe main.cc)
target_link_libraries(floe PRIVATE floe_cases)

# The bending test's plot (bending/plot_bending.py) needs python3 with matplotlib: Debian's
# /usr/bin/python3 first, since a python3 earlier on PATH (pyenv) may lack matplotlib. Without
# one a bending run says so and goes on. Only bending/plot.cc sees the two paths.
find_program(FLOE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FLOE_PYTHON3)
  find_program(FLOE_PYTHON3 python3)
endif()
set(floe_python3 "${FLOE_PYTHON3}")
if(NOT FLOE_PYTHON3)
  set(floe_python3 "")
endif()
set_source_files_properties(bending/plot.cc PROPERTIES COMPILE_DEFINITIONS
  "FLOE_PYTHON3=\"${floe_python3}\";FLOE_PLOT_BENDING_SCRIPT=\"${CMAKE_CURRENT_SOURCE_DIR}/bending/plot_bending.py\"")
