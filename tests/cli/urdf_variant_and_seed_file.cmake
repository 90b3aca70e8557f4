# A scenario whose robot.model names a URDF: a variant of the bundled DRC-HUBO (torso 2 kg
# heavier, the neck's yaw limited to +-1 rad), planned by htamp-plan and checked by htamp-validate
# against that same variant. The grasp seeds are written (--save-seeds) and read back (--seeds):
# the same seeds and seed give the same plan file (the two wall-clock figures blanked).
# Invoked by ctest with -DPLAN=... -DVALIDATE=... -DURDF=<bundled urdf> -DSCENARIO=... -DOUT=...
include(${CMAKE_CURRENT_LIST_DIR}/plan_text.cmake)
file(MAKE_DIRECTORY ${OUT})
file(READ ${URDF} urdf)
foreach(pair "<mass value=\"8.95351612283643\" />|<mass value=\"10.95351612283643\" />"
             "<limit effort=\"10.0\" lower=\"-2\" upper=\"2\" velocity=\"10.0\" />|<limit effort=\"10.0\" lower=\"-1\" upper=\"1\" velocity=\"10.0\" />")
  string(REPLACE "|" ";" parts "${pair}")
  list(GET parts 0 from)
  list(GET parts 1 to)
  string(FIND "${urdf}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${URDF}: no '${from}' to change")
  endif()
  string(REPLACE "${from}" "${to}" urdf "${urdf}")
endforeach()
file(WRITE ${OUT}/variant.urdf "${urdf}")
file(READ ${SCENARIO} text)
string(REPLACE "\"model\": \"drchubo\"" "\"model\": \"variant.urdf\"" text "${text}")
file(WRITE ${OUT}/variant_scenario.json "${text}")

function(plan_and_validate run)
  file(REMOVE ${OUT}/${run}.json)
  execute_process(COMMAND ${PLAN} ${OUT}/variant_scenario.json --seed 3 --time-limit 120 --quiet
                          --out ${OUT}/${run}.json ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 250)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "htamp-plan (${run}): exit status ${rc}\n${out}${err}")
  endif()
  execute_process(COMMAND ${VALIDATE} ${OUT}/variant_scenario.json ${OUT}/${run}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE vout ERROR_VARIABLE verr TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "htamp-validate (${run}): exit status ${rc}\n${vout}${verr}")
  endif()
  message(STATUS "${run}: ${vout}")
endfunction()

plan_and_validate(generated_seeds --save-seeds ${OUT}/seeds.json)
plan_and_validate(seed_file --seeds ${OUT}/seeds.json)
read_plan_untimed(${OUT}/generated_seeds.json plan_generated_seeds)
read_plan_untimed(${OUT}/seed_file.json plan_seed_file)
if(NOT plan_generated_seeds STREQUAL plan_seed_file)
  message(FATAL_ERROR "the saved seeds gave another plan: ${OUT}/generated_seeds.json, ${OUT}/seed_file.json")
endif()
message(STATUS "the variant planned and validated; its seeds saved and read back give the same plan")
