# Runs htamp-plan twice with the same scenario and seed, in two processes: the plan files must be
# identical byte for byte once the two wall-clock figures (planning_time_s and footstep_time_s,
# the only measured quantities in a plan file) are blanked.
# Invoked by ctest with -DPLAN=... -DSCENARIO=... -DOUT=... [-DARGS=...] [-DARGS_1=...] [-DARGS_2=...]:
# ARGS (default `--strategy rrt --seed 7`) go to both runs, ARGS_1 and ARGS_2 to one each (e.g.
# --threads 1 and --threads 2: the plan is the same for any thread count).
include(${CMAKE_CURRENT_LIST_DIR}/plan_text.cmake)
if(NOT DEFINED ARGS)
  set(ARGS --strategy rrt --seed 7)
endif()
file(MAKE_DIRECTORY ${OUT})
foreach(run 1 2)
  execute_process(COMMAND ${PLAN} ${SCENARIO} ${ARGS} ${ARGS_${run}} --time-limit 120 --quiet --out ${OUT}/run${run}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 250)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "htamp-plan run ${run} (${ARGS} ${ARGS_${run}}): exit status ${rc}\n${out}${err}")
  endif()
  read_plan_untimed(${OUT}/run${run}.json plan${run})
endforeach()
if(NOT plan1 STREQUAL plan2)
  message(FATAL_ERROR "two different plans (${ARGS_1} / ${ARGS_2}): ${OUT}/run1.json and ${OUT}/run2.json")
endif()
string(LENGTH "${plan1}" n)
message(STATUS "two runs (${ARGS_1} / ${ARGS_2}), one plan (${n} bytes, timing blanked)")
