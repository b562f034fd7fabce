# The cases' units (GoogleTest, against floe_cases), and end-to-end tests of the floe executable.
floe_test_folder(cases MPI_MAIN LIBS floe_cases)
# The bending tests and the reader's read the scene files they test.
foreach(name cases_test_bending cases_test_long_bending cases_test_scene_reader)
  if(TARGET ${name})
    target_compile_definitions(${name} PRIVATE FLOE_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  endif()
endforeach()
# An end-to-end test: SCRIPT (in this folder) run on the floe executable and the default scene,
# with any further arguments; LABEL fast or long.
function(floe_script_test name label script)
  add_test(NAME cases.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:floe>
                                      ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm ${ARGN})
  if(label STREQUAL "long")
    set_tests_properties(cases.${name} PROPERTIES LABELS long TIMEOUT 1800)
  else()
    set_tests_properties(cases.${name} PROPERTIES LABELS fast TIMEOUT 600)
  endif()
endfunction()
foreach(mode elastic implicit rigid)
  floe_script_test(RestartedRunMatchesTheUninterruptedOne.${mode} fast restart.sh ${mode})
endforeach()
floe_script_test(TheReportRendersFromAShortRun fast report_renders.sh --set "Run/end time=0.12")
floe_script_test(TheSweepTablesEachMembersSummary fast sweep.sh)
floe_script_test(ARunDoneWritesItsFinalState fast final_state.sh)
floe_script_test(TheReportOfAFlexibleRunAndItsRigidTwinRenders fast flexible_report.sh)
floe_script_test(DefaultSceneBreaksTheIceWithCroasdaleLoads long default_scene_loads.sh)
floe_script_test(AStiffHeavyFlexibleConeGivesTheRigidConesLoads long stiff_structure_is_rigid.sh)
add_test(NAME cases.TheLoadPeriodOfASawToothIsItsPeriod
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_load_period.py ${PROJECT_SOURCE_DIR}/cases/report/load_period.py)
set_tests_properties(cases.TheLoadPeriodOfASawToothIsItsPeriod PROPERTIES LABELS fast TIMEOUT 120)
add_test(NAME cases.TheLoadFrequencyAcrossSpeedsIsFittedFromEachRunsPeriodogram
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_across_runs_period.py ${PROJECT_SOURCE_DIR}/cases/report/floe_report.py)
set_tests_properties(cases.TheLoadFrequencyAcrossSpeedsIsFittedFromEachRunsPeriodogram PROPERTIES LABELS fast TIMEOUT 120)
add_test(NAME cases.APairedWindowGivesTheDifferenceOfTwoRunsWithItsUncertainty
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_paired_window.py ${PROJECT_SOURCE_DIR}/cases/report/paired_window.py)
set_tests_properties(cases.APairedWindowGivesTheDifferenceOfTwoRunsWithItsUncertainty PROPERTIES LABELS fast TIMEOUT 120)
add_test(NAME cases.TheBrokenPiecesOfAFrameAreItsUnbondedSetsWithTheirLengthAndBuoyancy
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_pieces.py ${PROJECT_SOURCE_DIR}/cases/report/pieces.py)
set_tests_properties(cases.TheBrokenPiecesOfAFrameAreItsUnbondedSetsWithTheirLengthAndBuoyancy PROPERTIES LABELS fast TIMEOUT 120)
add_test(NAME cases.TheBlockMeansOfALoadThatSettlesShowItsRiseAndItsLevel
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_block_means.py ${PROJECT_SOURCE_DIR}/cases/report/block_means.py)
set_tests_properties(cases.TheBlockMeansOfALoadThatSettlesShowItsRiseAndItsLevel PROPERTIES LABELS fast TIMEOUT 120)
add_test(NAME cases.TheFirstFailureOfARunIsItsFirstBrokenBondsAndTheLoadUpToThem
         COMMAND ${FLOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_first_failure.py ${PROJECT_SOURCE_DIR}/cases/report/first_failure.py)
set_tests_properties(cases.TheFirstFailureOfARunIsItsFirstBrokenBondsAndTheLoadUpToThem PROPERTIES LABELS fast TIMEOUT 120)
