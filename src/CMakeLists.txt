# htamp_compiled: the library's heavy non-template functions compiled once (config.hpp:
# HTAMP_SEPARATE_COMPILATION), one unit per folder of include/htamp, and one per bundled robot
# (drchubo.cpp, jvrc1.cpp) so that the robots compile in parallel. The project's programs, tests
# and benchmarks link it through htamp_instances, so all their units see the same declarations; a
# consumer of the package gets the header-only library unless it does the same. It needs every
# component (URDF loading, the robots), so htamp::humanoid.
add_library(htamp_compiled STATIC ik.cpp kinematics.cpp collision.cpp robots.cpp drchubo.cpp jvrc1.cpp)
target_link_libraries(htamp_compiled PUBLIC htamp::humanoid PRIVATE htamp_warnings)
target_compile_definitions(htamp_compiled PUBLIC HTAMP_SEPARATE_COMPILATION)
