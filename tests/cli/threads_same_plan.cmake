# Runs htamp-plan with --threads 1 and --threads 2 on the same scenario and seed: the plan files
# must be identical once the two wall-clock figures are blanked (PlannerOptions::threads: every
# state check's answer depends on its state alone, whichever thread makes it).
# Invoked by ctest with -DPLAN=... -DSCENARIO=... -DSEED=... -DOUT=...
include(${CMAKE_CURRENT_LIST_DIR}/plan_text.cmake)
file(MAKE_DIRECTORY ${OUT})
foreach(threads 1 2)
  execute_process(COMMAND ${PLAN} ${SCENARIO} --seed ${SEED} --threads ${threads} --time-limit 120 --quiet
                          --out ${OUT}/threads${threads}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 250)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "htamp-plan --threads ${threads}: exit status ${rc}\n${out}${err}")
  endif()
  read_plan_untimed(${OUT}/threads${threads}.json plan${threads})
endforeach()
if(NOT plan1 STREQUAL plan2)
  message(FATAL_ERROR "--threads 1 and --threads 2 gave two different plans: ${OUT}/threads1.json and ${OUT}/threads2.json")
endif()
string(LENGTH "${plan1}" n)
message(STATUS "--threads 1 and 2, one plan (${n} bytes, timing blanked)")
