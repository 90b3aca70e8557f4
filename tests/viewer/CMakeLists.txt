# The replay page in a real browser (docs/viewer.md): Debian's chromium, headless, WebGL
# by SwiftShader. The fixture viewer/install_chromium installs chromium when it is missing (root
# only; otherwise it fails and every browser test fails with it: never skipped in silence).
# viewer/blocks_plan plans blocks (seed 1) with htamp-plan --html; htamp-view writes the same page.
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(blocks ${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.py)
find_program(HTAMP_PYTHON3 python3 REQUIRED)

add_test(NAME viewer/install_chromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install-chromium)
set_tests_properties(viewer/install_chromium PROPERTIES FIXTURES_SETUP chromium TIMEOUT 900 RUN_SERIAL TRUE)

add_test(NAME viewer/blocks_plan
         COMMAND $<TARGET_FILE:htamp-plan> ${blocks} --seed 1 --quiet --out ${out}/blocks.plan.json
                 --html ${out}/blocks.plan.html)
set_tests_properties(viewer/blocks_plan PROPERTIES FIXTURES_SETUP blocks_replay TIMEOUT 300)
# htamp-view writes, byte for byte, the page htamp-plan --html wrote.
add_test(NAME viewer/view_matches_plan_html
         COMMAND ${CMAKE_COMMAND} -DVIEW=$<TARGET_FILE:htamp-view> -DSCENARIO=${blocks} -DPLAN=${out}/blocks.plan.json
                 -DEXPECTED=${out}/blocks.plan.html -DOUT=${out}/blocks.view.html
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/view_matches.cmake)
set_tests_properties(viewer/view_matches_plan_html PROPERTIES FIXTURES_REQUIRED blocks_replay)

function(htamp_browser_test name)
  add_test(NAME viewer/${name}
           COMMAND ${HTAMP_PYTHON3} ${check} ${ARGN} --html ${out}/blocks.plan.html --plan ${out}/blocks.plan.json
                   --work ${out}/${name})
  set_tests_properties(viewer/${name} PROPERTIES FIXTURES_REQUIRED "chromium;blocks_replay" TIMEOUT 300)
endfunction()
htamp_browser_test(blocks_pick_palm_pose pick_palm)
htamp_browser_test(blocks_final_blocks final_blocks)
htamp_browser_test(blocks_screenshot screenshot --scenario ${blocks})
# The test of the tests: the same palm check on a copy of the page with a script error must fail.
htamp_browser_test(broken_page pick_palm --break-page)
set_tests_properties(viewer/broken_page PROPERTIES WILL_FAIL TRUE)

# htamp-view on bad input: exit 2, what is wrong named.
set(plans ${PROJECT_SOURCE_DIR}/tests/data/plans)
function(htamp_view_cli_test name expect match)
  add_test(NAME viewer/cli_${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-view> "-DARGS=${ARGN}"
                   -DEXPECT=${expect} "-DMATCH=${match}" -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
endfunction()
htamp_view_cli_test(missing_file 2 "nowhere.json" ${plans}/room.json ${plans}/nowhere.json -o ${out}/x.html)
htamp_view_cli_test(bad_json 2 "bad_not_json.json: line 2" ${plans}/room.json ${plans}/bad_not_json.json -o ${out}/x.html)
htamp_view_cli_test(no_output 2 "no output file given" ${plans}/room.json ${plans}/valid_move_pick_place.json)
htamp_view_cli_test(other_scenario 2 "the plan is for scenario" ${blocks} ${plans}/valid_move_pick_place.json -o ${out}/x.html)
htamp_view_cli_test(usage 2 "usage: htamp-view" ${plans}/room.json)
htamp_view_cli_test(written 0 "replay of" ${plans}/room.json ${plans}/valid_move_pick_place.json -o ${out}/room.html)
