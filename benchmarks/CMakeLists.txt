find_package(benchmark REQUIRED)

# One benchmark binary per group: benchmarks/<group>.cpp -> bench_<group>, run by benchmarks/run.
file(GLOB HTAMP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS HTAMP_BENCH_SOURCES)
  get_filename_component(group ${src} NAME_WE)
  add_executable(bench_${group} ${src})
  target_link_libraries(bench_${group} PRIVATE htamp_instances benchmark::benchmark htamp_warnings)
  htamp_use_programs_pch(bench_${group})
  target_include_directories(bench_${group} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(bench_${group} PRIVATE HTAMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                                    HTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(bench_${group} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
