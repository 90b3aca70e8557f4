# htamp_compiled: the library's heavy non-template functions compiled once (config.hpp:
# HTAMP_SEPARATE_COMPILATION), one unit per folder of include/htamp, each including the `.ipp`
# files of its folder. The project's programs, tests and benchmarks link it through
# htamp_instances, so all their units see the same declarations; a consumer of the package gets
# the header-only library unless it does the same.
add_library(htamp_compiled STATIC ik.cpp io.cpp)
target_link_libraries(htamp_compiled PUBLIC htamp::humanoid PRIVATE htamp_warnings)
target_compile_definitions(htamp_compiled PUBLIC HTAMP_SEPARATE_COMPILATION)
