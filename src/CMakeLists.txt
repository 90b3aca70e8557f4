# htamp_compiled: the library's heavy non-template functions compiled once (config.hpp:
# HTAMP_SEPARATE_COMPILATION): each unit includes the `.ipp` files it compiles (io.cpp: io/;
# robots.cpp: the bundled robots and the kinematics/, collision/ and ik/ they are built from). Two
# units, because each pays for the headers it includes (three took htamp-plan 132.8 s from cold,
# two 122.6 s). The project's programs, tests and benchmarks link it through htamp_instances, so
# all their units see the same declarations; a consumer of the package gets the header-only
# library unless it does the same. It compiles URDF loading and the robots, so it needs every
# component (htamp::humanoid).
# With clang the programs' units share one precompiled header of the library
# (tools/instances/programs_pch.hpp, REUSE_FROM; CMake adds -fpch-instantiate-templates): each of
# htamp-plan's units parsed the same headers again, 4 to 13 s each. Its targets must have the same
# definitions and options as this one. Not with g++ (programs_pch.hpp says why). Defined first, with
# src/ the first folder of the build: Ninja starts ready units in the order of the build file.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_library(htamp_programs_pch OBJECT ${PROJECT_SOURCE_DIR}/tools/instances/programs_pch.cpp)
  target_link_libraries(htamp_programs_pch PRIVATE htamp::humanoid htamp_warnings)
  target_compile_definitions(htamp_programs_pch PRIVATE HTAMP_SEPARATE_COMPILATION)
  target_precompile_headers(htamp_programs_pch PRIVATE ${PROJECT_SOURCE_DIR}/tools/instances/programs_pch.hpp)
endif()
# htamp_use_programs_pch(<target>): the target's units include the programs' precompiled header.
function(htamp_use_programs_pch target)
  if(TARGET htamp_programs_pch)
    target_precompile_headers(${target} REUSE_FROM htamp_programs_pch)
  endif()
endfunction()

add_library(htamp_compiled STATIC io.cpp robots.cpp)
target_link_libraries(htamp_compiled PUBLIC htamp::humanoid PRIVATE htamp_warnings)
target_compile_definitions(htamp_compiled PUBLIC HTAMP_SEPARATE_COMPILATION)

htamp_use_programs_pch(htamp_compiled)
# io.cpp starts at once beside the precompiled header, which it does not need: it compiles in
# about the time the header takes, so the two cores are busy from the first second.
set_source_files_properties(io.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
