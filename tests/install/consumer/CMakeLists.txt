# A downstream project, as a user writes it: either against the installed package
# (find_package) or with htamp's source tree beside it (add_subdirectory).
cmake_minimum_required(VERSION 3.25)
project(htamp_consumer LANGUAGES CXX)
set(HTAMP_CONSUMER_MODE "installed" CACHE STRING "installed or subdirectory")
if(HTAMP_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${HTAMP_SOURCE_DIR} htamp EXCLUDE_FROM_ALL)
else()
  find_package(htamp CONFIG REQUIRED)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE htamp::htamp)
# A downstream planner (plan.cpp), built where the tests ask for it (tests/install/run: the
# installed package), since it compiles the planner's templates.
option(HTAMP_CONSUMER_PLAN "also build consumer_plan" OFF)
if(HTAMP_CONSUMER_PLAN)
  add_executable(consumer_plan plan.cpp)
  target_link_libraries(consumer_plan PRIVATE htamp::htamp)
endif()
