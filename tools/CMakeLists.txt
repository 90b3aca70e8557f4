# htamp-plan, htamp-validate and htamp-view (see tools/*.cpp): built into ${PROJECT_BINARY_DIR}/bin, installed to bin/.
set(HTAMP_TOOLS htamp-validate htamp-plan htamp-view)

add_executable(htamp-validate htamp_validate.cpp)
add_executable(htamp-plan htamp_plan.cpp)
add_executable(htamp-view htamp_view.cpp)
include(viewer/three_js.cmake)  # htamp_three_js: three.js embedded for the replay pages (docs/viewer.md)
target_link_libraries(htamp-plan PRIVATE htamp_three_js)
target_link_libraries(htamp-view PRIVATE htamp_three_js)

target_link_libraries(htamp-plan PRIVATE htamp_instances_plan)
target_link_libraries(htamp-validate PRIVATE htamp_instances_validate)
foreach(tool IN LISTS HTAMP_TOOLS)
  target_link_libraries(${tool} PRIVATE htamp_instances_robots htamp_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  htamp_use_programs_pch(${tool})
endforeach()

if(HTAMP_INSTALL)
  install(TARGETS ${HTAMP_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Command-line tests of htamp-validate on the plan files of tests/data/plans.
if(HTAMP_BUILD_TESTS)
  set(plans ${PROJECT_SOURCE_DIR}/tests/data/plans)
  function(htamp_validate_cli_test name expect match)
    add_test(NAME validate/cli_${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-validate> "-DARGS=${ARGN}"
                     -DEXPECT=${expect} "-DMATCH=${match}"
                     -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  endfunction()
  # (a valid plan through the command line: tests/cli/plan_and_validate.cmake, on planner output)
  htamp_validate_cli_test(route_through_wall 1 "route_collision.*obstacle wall"
                          ${plans}/room.json ${plans}/invalid_route_through_wall.json)
  htamp_validate_cli_test(unsolved 1 "plan not solved: timeout" ${plans}/room.json ${plans}/unsolved_timeout.json)
  htamp_validate_cli_test(missing_file 2 "nowhere.json" ${plans}/room.json ${plans}/nowhere.json)
  htamp_validate_cli_test(bad_json 2 "bad_not_json.json: line 2"
                          ${plans}/room.json ${plans}/bad_not_json.json)
  htamp_validate_cli_test(plan_as_scenario 2 "valid_move_pick_place.json: format"
                          ${plans}/valid_move_pick_place.json ${plans}/valid_move_pick_place.json)
  htamp_validate_cli_test(usage 2 "usage: htamp-validate" ${plans}/room.json)
  # A robot.model that names no bundled robot: bad input for both programs, the field and name given.
  set(unknown_robot ${PROJECT_SOURCE_DIR}/tests/data/bad/robot_name/unknown_name.json)
  htamp_validate_cli_test(unknown_robot_name 2 "unknown_name.json: robot.model: no bundled robot is named .nao."
                          ${unknown_robot} ${plans}/valid_move_pick_place.json)
  add_test(NAME plan/cli_unknown_robot_name
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan> "-DARGS=${unknown_robot}" -DEXPECT=2
                   "-DMATCH=unknown_name.json: robot.model: no bundled robot is named .nao. .bundled: .drchubo."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
endif()
