# The cases' units (GoogleTest, against floe_cases), and end-to-end tests of the floe executable.
floe_test_folder(cases MPI_MAIN LIBS floe_cases)
# The bending tests and the reader's read the scene files they test.
foreach(name cases_test_bending cases_test_long_bending cases_test_scene_reader)
  if(TARGET ${name})
    target_compile_definitions(${name} PRIVATE FLOE_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  endif()
endforeach()
foreach(mode elastic rigid)
  add_test(NAME cases.RestartedRunMatchesTheUninterruptedOne.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm
                   ${mode})
  set_tests_properties(cases.RestartedRunMatchesTheUninterruptedOne.${mode} PROPERTIES LABELS fast TIMEOUT 600)
endforeach()
add_test(NAME cases.TheReportRendersFromAShortRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_renders.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm
                 --set "Run/end time=0.12")
set_tests_properties(cases.TheReportRendersFromAShortRun PROPERTIES LABELS fast TIMEOUT 600)
add_test(NAME cases.TheSweepTablesEachMembersSummary
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm)
set_tests_properties(cases.TheSweepTablesEachMembersSummary PROPERTIES LABELS fast TIMEOUT 600)
add_test(NAME cases.DefaultSceneBreaksTheIceWithCroasdaleLoads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default_scene_loads.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm)
set_tests_properties(cases.DefaultSceneBreaksTheIceWithCroasdaleLoads PROPERTIES LABELS long TIMEOUT 1800)
add_test(NAME cases.AStiffHeavyFlexibleConeGivesTheRigidConesLoads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stiff_structure_is_rigid.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm)
set_tests_properties(cases.AStiffHeavyFlexibleConeGivesTheRigidConesLoads PROPERTIES LABELS long TIMEOUT 1800)
add_test(NAME cases.ARunDoneWritesItsFinalState
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/final_state.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm)
set_tests_properties(cases.ARunDoneWritesItsFinalState PROPERTIES LABELS fast TIMEOUT 600)
add_test(NAME cases.TheReportOfAFlexibleRunAndItsRigidTwinRenders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flexible_report.sh $<TARGET_FILE:floe> ${PROJECT_SOURCE_DIR}/cases/demo_cone.prm)
set_tests_properties(cases.TheReportOfAFlexibleRunAndItsRigidTwinRenders PROPERTIES LABELS fast TIMEOUT 600)
