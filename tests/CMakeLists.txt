find_package(Catch2 2 REQUIRED)
include(Catch)

# One test executable per top folder (tests/<folder>/*.cpp -> test_<folder>), sharing one main.
add_library(htamp_catch_main STATIC support/catch_main.cpp)
target_link_libraries(htamp_catch_main PUBLIC Catch2::Catch2 htamp_instances htamp_warnings)
target_include_directories(htamp_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(htamp_catch_main PUBLIC
  HTAMP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HTAMP_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference")  # copies of ../shared reference data
if(HTAMP_SANITIZE)
  target_compile_definitions(htamp_catch_main PUBLIC HTAMP_TEST_SANITIZED=1)  # tests that only cost time skip
endif()

# One precompiled header shared by every test target (REUSE_FROM): Eigen and Catch2, and with clang
# also the library headers the programs precompile (tools/instances/programs_pch.hpp). Not the
# library with g++: there a header-only library's inline functions instantiate their templates in
# every unit that includes them, used or not, so a precompiled <htamp/htamp.hpp> made each unit pay
# for all of it (an empty unit including it took ~75 s of template instantiation). clang
# instantiates them once, in the header (-fpch-instantiate-templates).
add_library(htamp_test_pch OBJECT support/pch.cpp)
target_link_libraries(htamp_test_pch PRIVATE htamp_catch_main)
target_precompile_headers(htamp_test_pch PRIVATE <Eigen/Core> <Eigen/Geometry> <vector> <catch2/catch.hpp>)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_precompile_headers(htamp_test_pch PRIVATE ${PROJECT_SOURCE_DIR}/tools/instances/programs_pch.hpp)
endif()
# Folders whose files define the same helper names, kept as one unit per file.
set(HTAMP_TEST_NO_UNITY fuzz)

# Folders a build leaves out (scripts/test: the sanitizer build skips parallel/, which ThreadSanitizer
# runs, and fuzz/, whose bodies the libFuzzer stage runs under the same sanitizers).
set(HTAMP_TEST_SKIP_FOLDERS "" CACHE STRING "test folders not built (a ;-list, e.g. parallel;fuzz)")
file(GLOB HTAMP_TEST_FOLDERS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS HTAMP_TEST_FOLDERS)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder} OR folder MATCHES "^(support|data|install|consumer|compile_fail)$"
     OR folder IN_LIST HTAMP_TEST_SKIP_FOLDERS)
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${folder} ${sources})
  target_link_libraries(test_${folder} PRIVATE htamp_catch_main)
  # One unit per folder (a unity build): the units of a folder instantiate the same templates for
  # the same robot (the IK, the walking planners, the samplers), which one unit compiles once.
  if(NOT folder IN_LIST HTAMP_TEST_NO_UNITY)
    set_target_properties(test_${folder} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_precompile_headers(test_${folder} REUSE_FROM htamp_test_pch)
  catch_discover_tests(test_${folder} TEST_PREFIX "${folder}/" PROPERTIES TIMEOUT 600)
endforeach()

# Negative compile tests: a robot missing one requirement of walking_robot / humanoid_robot is
# rejected by the concept (tests/compile_fail/check.cmake compiles each case with -fsyntax-only).
# Not in the sanitizer build: nothing runs, and the Release build already compiles them.
if(NOT HTAMP_SANITIZE)
set(htamp_cf_includes ${PROJECT_SOURCE_DIR}/include)
foreach(dep Eigen3::Eigen nlohmann_json::nlohmann_json)
  get_target_property(dirs ${dep} INTERFACE_INCLUDE_DIRECTORIES)
  list(APPEND htamp_cf_includes ${dirs})
endforeach()
list(REMOVE_ITEM htamp_cf_includes /usr/include)  # a system directory as -isystem breaks include_next
string(REPLACE ";" "|" htamp_cf_includes "${htamp_cf_includes}")
foreach(range 0:1 2:3 4:5 6:7)  # cases of robot_concepts.cpp, two a test so that ctest -j runs them side by side
  string(REPLACE ":" ";" ends ${range})
  list(GET ends 0 first)
  list(GET ends 1 last)
  add_test(NAME compile_fail/robot_concepts_${first}_${last}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/robot_concepts.cpp
                   -DFIRST=${first} -DLAST=${last} "-DINCLUDES=${htamp_cf_includes}" "-DMATCH=walking_robot|humanoid_robot"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compile_fail -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check.cmake)
  set_tests_properties(compile_fail/robot_concepts_${first}_${last} PROPERTIES TIMEOUT 600)
endforeach()
endif()

# The command line on bad input: every file of the bad-scenario corpus exits 2 with its field named.
if(TARGET htamp-plan)
  add_test(NAME cli/bad_scenarios
           COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/data/bad/scenario
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_scenarios
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_scenarios.cmake)
endif()

# The command line on bad robot models (a scenario's robot.model naming a URDF) and bad seed files
# (--seeds): exit 2, the file and what in it is wrong named, no output left behind. Under the
# sanitizers urdfdom's own leak on one rejected file is suppressed (tests/support/lsan.supp).
if(TARGET htamp-plan)
  add_test(NAME cli/bad_models_and_seeds
           COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json
                   -DURDFS=${CMAKE_CURRENT_SOURCE_DIR}/data/bad/urdf -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/data/bad/seeds
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_models_and_seeds
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_models_and_seeds.cmake)
  set_tests_properties(cli/bad_models_and_seeds PROPERTIES TIMEOUT 600
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
endif()

# The scenarios end to end with a fixed seed, each plan re-checked by the independent validator:
# a small sweep of scenarios and route strategies (benchmarks/run scenarios runs 20 seeds of each).
# Deferred routes fail on swap and puzzle by design (as in the paper): checked on blocks only.
if(TARGET htamp-plan AND TARGET htamp-validate)
  # A run may name its seed and a bound on the search's expansions (scenario:strategy:seed:max).
  # The JVRC-1's puzzle at seed 3 sat on an h_FF plateau after the first block (36890 expansions,
  # 44 s; enforced hill climbing took the walks to every sampled stance before the chain of
  # relaxed-plan steps that leaves it); with preferred successors first it took 1177, and with
  # the samples drawn since (no standing shortcuts in the search, sin_cos) 10071 on an h = 5
  # plateau (6 s): the bound of 15000 still fails the old search. The DRC-HUBO's puzzle at seed 69
  # stayed at its start (every walk from it ended in an unfinished evaluation, dropped) until EHC
  # parked such states for a round left with its own state alone: 357 expansions (168 with the
  # samples of 2026-12-24 morning; 8961, 3.9 s, with the standing RRT-connect's shorter steps: the
  # bound of 15000 still fails the search that never left the start). Seed 89 sat on a plateau
  # that new samples never left (12932 expansions in 20 s) until a round of 2000 expansions without
  # a better h hands over to the deferred search (HbfParams::ehc_stall_expansions): 2420, 3.1 s.
  foreach(run blocks:star blocks:rrt blocks:deferred swap:star swap:rrt puzzle:star puzzle:rrt
              blocks_jvrc1:star swap_jvrc1:star puzzle_jvrc1:star puzzle_jvrc1:star:3:15000 puzzle:star:69:15000
              puzzle:star:89:5000)
    string(REPLACE ":" ";" parts ${run})
    list(GET parts 0 scenario)
    list(GET parts 1 strategy)
    set(seed 1)
    set(max_expansions 0)
    set(name cli/plan_and_validate_${scenario}_${strategy})
    list(LENGTH parts n)
    if(n GREATER 2)
      list(GET parts 2 seed)
      list(GET parts 3 max_expansions)
      set(name ${name}_seed${seed})
    endif()
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan> -DVALIDATE=$<TARGET_FILE:htamp-validate>
                     -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/${scenario}.json -DSTRATEGY=${strategy}
                     -DSEED=${seed} -DMAX_EXPANSIONS=${max_expansions} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenarios/seed${seed}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_and_validate.cmake)
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  endforeach()
  # Room layouts (examples/scenarios/layouts/): tables against a wall, in a corner, back to back,
  # and in a gap the walking volume fits only facing the table; each reached from its open sides.
  foreach(layout wall_and_corner back_to_back narrow_gap)
    add_test(NAME cli/plan_and_validate_layout_${layout}
             COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan> -DVALIDATE=$<TARGET_FILE:htamp-validate>
                     -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/layouts/${layout}.json -DSTRATEGY=star
                     -DSEED=1 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenarios
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_and_validate.cmake)
    set_tests_properties(cli/plan_and_validate_layout_${layout} PROPERTIES TIMEOUT 300)
  endforeach()
  # Deferred routes on swap and puzzle: the search solves with straight-line stand-ins, and the route
  # planned afterwards for a step that walks through a force field's room has no path (as in the
  # paper, where the deferred strategy failed these two scenarios): exit 1, that reason given.
  foreach(scenario swap puzzle)
    add_test(NAME cli/deferred_reason_${scenario}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                     "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/${scenario}.json;--strategy;deferred;--seed;1"
                     -DEXPECT=1 "-DMATCH=not solved: infeasible: deferred route of action [0-9]+ has no path"
                     -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
    set_tests_properties(cli/deferred_reason_${scenario} PROPERTIES TIMEOUT 300)
  endforeach()
  # The red-black heuristic on the command line: the puzzle solved with it (JVRC-1, seed 1, about
  # 2 s), and a heuristic it does not know refused as bad input.
  add_test(NAME cli/heuristic_rb_puzzle
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/puzzle_jvrc1.json;--heuristic;rb;--seed;1;--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/heuristic_rb.plan.json"
                   -DEXPECT=0 "-DMATCH=seed 1: solved"
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  set_tests_properties(cli/heuristic_rb_puzzle PROPERTIES TIMEOUT 300)
  # h_FF and the red-black value taking turns in the deferred search: the DRC-HUBO's puzzle at seed
  # 1, where deferred search with h_FF alone times out (60 s), solved in about a second.
  add_test(NAME cli/heuristic_ff_rb_gbfs_puzzle
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/puzzle.json;--search;gbfs;--heuristic;ff+rb;--seed;1;--time-limit;30;--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/heuristic_ff_rb.plan.json"
                   -DEXPECT=0 "-DMATCH=seed 1: solved"
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  set_tests_properties(cli/heuristic_ff_rb_gbfs_puzzle PROPERTIES TIMEOUT 300)
  add_test(NAME cli/heuristic_bad_value
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json;--heuristic;lama"
                   -DEXPECT=2 "-DMATCH=--heuristic must be ff, rb .red-black., ff.rb .both, taking turns., add or max, not .lama."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  add_test(NAME cli/elimination_draws_bad_value
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json;--elimination-draws;-2"
                   -DEXPECT=2 "-DMATCH=--elimination-draws must be a whole number in .-1, 1000., not .-2."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  add_test(NAME cli/max_detour_bad_value
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json;--max-detour;0.9"
                   -DEXPECT=2 "-DMATCH=--max-detour must be 0 .off. or a ratio in .1, 10., not .0.9."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  add_test(NAME cli/approach_lift_bad_value
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json;--approach-lift;-0.1"
                   -DEXPECT=2 "-DMATCH=--approach-lift must be a height in .0, 0.5. m, not .-0.1."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  add_test(NAME cli/threads_bad_value
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:htamp-plan>
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json;--threads;0"
                   -DEXPECT=2 "-DMATCH=--threads must be a whole number in .1, 64., not .0."
                   -P ${PROJECT_SOURCE_DIR}/tests/validate/check_exit.cmake)
  # A URDF variant of the DRC-HUBO planned and validated; its grasp seeds saved and read back.
  add_test(NAME cli/urdf_variant_and_seed_file
           COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan> -DVALIDATE=$<TARGET_FILE:htamp-validate>
                   -DURDF=${PROJECT_SOURCE_DIR}/data/robots/drchubo/drchubo.urdf
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/blocks.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/urdf_variant -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/urdf_variant_and_seed_file.cmake)
  set_tests_properties(cli/urdf_variant_and_seed_file PROPERTIES TIMEOUT 500)
  # Same seed, same plan file, across processes (the two wall-clock figures aside).
  add_test(NAME cli/same_seed_same_plan
           COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/swap.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/same_seed -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/same_seed_same_plan.cmake)
  set_tests_properties(cli/same_seed_same_plan PROPERTIES TIMEOUT 300)
  # One plan file whatever the thread count (the puzzle: the most constrained RRT-connect calls).
  add_test(NAME cli/threads_same_plan
           COMMAND ${CMAKE_COMMAND} -DPLAN=$<TARGET_FILE:htamp-plan>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/puzzle.json "-DARGS=--seed;3"
                   "-DARGS_1=--threads;1" "-DARGS_2=--threads;2"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/threads -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/same_seed_same_plan.cmake)
  set_tests_properties(cli/threads_same_plan PROPERTIES TIMEOUT 300)
endif()

# The replay page in headless Chromium, and htamp-view's command line (tests/viewer/CMakeLists.txt).
if(TARGET htamp-plan AND TARGET htamp-view)
  add_subdirectory(viewer)
endif()
