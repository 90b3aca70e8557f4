# The bundled robots' planner, validator and loading compiled once (instances.hpp and robots.hpp
# declare them), linked by the tools, the examples, the tests and the benchmarks instead of
# instantiated in each of their units. One library each, so that a program builds only the ones
# it calls (htamp-plan: robots, plan and validate, which the planner calls; htamp-validate: robots and
# validate).
# The planner first: it is the longest unit, and Ninja starts the ready units in the order of the
# build file.
foreach(part plan validate robots)
  if(part STREQUAL "robots")
    add_library(htamp_instances_${part} STATIC robots.cpp)
  else()
    add_library(htamp_instances_${part} STATIC ${part}_fcl.cpp)
  endif()
  target_link_libraries(htamp_instances_${part} PUBLIC htamp::htamp htamp_compiled PRIVATE htamp_warnings)
  target_include_directories(htamp_instances_${part} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  htamp_use_programs_pch(htamp_instances_${part})
endforeach()
# The planner validates a plan it shortened after the search (humanoid/planner.hpp).
target_link_libraries(htamp_instances_plan PUBLIC htamp_instances_validate)
add_library(htamp_instances INTERFACE)
target_link_libraries(htamp_instances INTERFACE htamp_instances_robots htamp_instances_plan htamp_instances_validate)
