# Plans a scenario with htamp-plan (fixed seed) and re-checks the plan with htamp-validate: the
# planner must solve it, the independent validator must find no violation, and no walking action
# may follow another (the planner joins consecutive walks into one).
# Invoked by ctest with -DPLAN=... -DVALIDATE=... -DSCENARIO=... -DOUT=... [-DSTRATEGY=star] [-DSEED=1]
# [-DMAX_EXPANSIONS=N: the search may expand at most N states].
if(NOT STRATEGY)
  set(STRATEGY star)
endif()
if(NOT SEED)
  set(SEED 1)
endif()
file(MAKE_DIRECTORY ${OUT})
get_filename_component(name ${SCENARIO} NAME_WE)
set(plan ${OUT}/${name}.${STRATEGY}.plan.json)
execute_process(COMMAND ${PLAN} ${SCENARIO} --strategy ${STRATEGY} --seed ${SEED} --time-limit 60 --quiet
                        --out ${plan} --svg ${OUT}/${name}.${STRATEGY}.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "htamp-plan ${name} (${STRATEGY}): exit status ${rc}\n${out}${err}")
endif()
if(MAX_EXPANSIONS)
  string(REGEX MATCH "expansions ([0-9]+)" found "${out}")
  if(NOT found OR CMAKE_MATCH_1 GREATER MAX_EXPANSIONS)
    message(FATAL_ERROR "htamp-plan ${name} (${STRATEGY}, seed ${SEED}): ${CMAKE_MATCH_1} expansions, more than ${MAX_EXPANSIONS}")
  endif()
endif()
execute_process(COMMAND ${VALIDATE} ${SCENARIO} ${plan}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "htamp-validate ${name}: exit status ${rc}\n${out}${err}")
endif()
file(READ ${plan} text)
string(JSON n LENGTH "${text}" actions)
set(previous "")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON type GET "${text}" actions ${i} type)
  if(type MATCHES "^move" AND previous MATCHES "^move")
    message(FATAL_ERROR "${name}: action ${i} (${type}) follows a ${previous}: consecutive walks were not joined")
  endif()
  set(previous ${type})
endforeach()
