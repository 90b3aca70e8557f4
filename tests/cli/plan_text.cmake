# read_plan_untimed(PATH OUT): the text of a plan file with its two wall-clock figures
# (planning_time_s, footstep_time_s: the only measured quantities in a plan file) blanked, so
# that two runs with the same inputs compare byte for byte.
function(read_plan_untimed path out)
  file(READ ${path} text)
  string(REGEX REPLACE "\"(planning|footstep)_time_s\": [-+0-9.eE]+" "\"\\1_time_s\": 0" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
