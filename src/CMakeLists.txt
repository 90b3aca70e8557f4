# htamp_compiled: the library's heavy non-template functions compiled once (config.hpp:
# HTAMP_SEPARATE_COMPILATION): each unit includes the `.ipp` files it compiles (io.cpp: io/;
# robots.cpp: the bundled robots and the kinematics/, collision/ and ik/ they are built from). Two
# units, because each pays for the headers it includes (three took htamp-plan 132.8 s from cold,
# two 122.6 s). The project's programs, tests and benchmarks link it through htamp_instances, so
# all their units see the same declarations; a consumer of the package gets the header-only
# library unless it does the same. It compiles URDF loading and the robots, so it needs every
# component (htamp::humanoid).
add_library(htamp_compiled STATIC io.cpp robots.cpp)
target_link_libraries(htamp_compiled PUBLIC htamp::humanoid PRIVATE htamp_warnings)
target_compile_definitions(htamp_compiled PUBLIC HTAMP_SEPARATE_COMPILATION)
