# The paper's three scenarios composed in C++ (examples/<name>.cpp -> build/bin/example_<name>),
# the way a downstream planner uses the library. Each also checks that it equals its scenario file.
# What they share (the run: plan, validate, write) is example_run.cpp, compiled once.
add_library(htamp_example_run STATIC example_run.cpp)
target_link_libraries(htamp_example_run PUBLIC htamp_instances PRIVATE htamp_warnings)
htamp_use_programs_pch(htamp_example_run)
foreach(name blocks swap puzzle)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE htamp_example_run htamp_warnings)
  htamp_use_programs_pch(example_${name})
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  if(HTAMP_BUILD_TESTS)
    add_test(NAME examples/${name}_equals_its_file
             COMMAND example_${name} --check-file ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${name}.json)
  endif()
endforeach()
