# Runs htamp-plan twice with the same scenario, strategy and seed, in two processes: the plan
# files must be identical byte for byte once the two wall-clock figures (planning_time_s and
# footstep_time_s, the only measured quantities in a plan file) are blanked.
# Invoked by ctest with -DPLAN=... -DSCENARIO=... -DOUT=...
include(${CMAKE_CURRENT_LIST_DIR}/plan_text.cmake)
file(MAKE_DIRECTORY ${OUT})
foreach(run 1 2)
  execute_process(COMMAND ${PLAN} ${SCENARIO} --strategy rrt --seed 7 --time-limit 120 --quiet --out ${OUT}/run${run}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 250)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "htamp-plan run ${run}: exit status ${rc}\n${out}${err}")
  endif()
  read_plan_untimed(${OUT}/run${run}.json plan${run})
endforeach()
if(NOT plan1 STREQUAL plan2)
  message(FATAL_ERROR "the same seed gave two different plans: ${OUT}/run1.json and ${OUT}/run2.json")
endif()
string(LENGTH "${plan1}" n)
message(STATUS "two runs, one plan (${n} bytes, timing blanked)")
