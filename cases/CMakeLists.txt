# The executable users run, and the library of what it does (scenes, parameters, the run loop
# and its monitors), which the tests link. Only cases/ speaks to deal.II's ParameterHandler.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3) # the analysis's spectra
file(GLOB FLOE_CASES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/parameters/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/monitors/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/bending/*.cc)
list(FILTER FLOE_CASES_SOURCES EXCLUDE REGEX "/main\\.cc$")
add_library(floe_cases ${FLOE_CASES_SOURCES})
target_include_directories(floe_cases PUBLIC ${PROJECT_SOURCE_DIR} ${DEAL_II_INCLUDE_DIRS})
# The report's, the sweep's and the bending test's figures: Debian's python3 (with
# python3-matplotlib) before any other on the path.
find_program(FLOE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FLOE_PYTHON NAMES python3 REQUIRED)
target_compile_definitions(floe_cases PRIVATE FLOE_VERSION="${PROJECT_VERSION}" FLOE_PYTHON="${FLOE_PYTHON}"
                           FLOE_REPORT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report/floe_report.py"
                           FLOE_SWEEP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report/floe_sweep.py"
                           FLOE_PLOT_BENDING_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bending/plot_bending.py")
target_link_libraries(floe_cases PUBLIC floe_coupling floe_dem_vtk nlohmann_json::nlohmann_json PkgConfig::FFTW3
                      ${DEAL_II_LIBRARIES_RELEASE})

add_executable(floe main.cc)
target_link_libraries(floe PRIVATE floe_cases)
