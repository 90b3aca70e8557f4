cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED PROJECT_NAME)
  set(HTAMP_MASTER_PROJECT ON)
else()
  set(HTAMP_MASTER_PROJECT OFF)
endif()

# One version number: include/htamp/version.hpp's, read here.
file(STRINGS include/htamp/version.hpp htamp_version_lines REGEX "#define HTAMP_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*HTAMP_VERSION_${part} ([0-9]+).*" "\\1" htamp_version_${part} "${htamp_version_lines}")
endforeach()
# Whether the Release flags are CMake's defaults, not the user's (read before project() sets them).
if(NOT DEFINED CMAKE_CXX_FLAGS_RELEASE)
  set(htamp_default_release_flags ON)
endif()
project(htamp VERSION ${htamp_version_MAJOR}.${htamp_version_MINOR}.${htamp_version_PATCH} LANGUAGES CXX
        DESCRIPTION "Humanoid task-and-motion planning with hybrid backward-forward search")
# htamp's own clang builds optimize at -O2, not CMake's -O3: the same plans at the same planning
# time (within 3 %, docs/testing.md), and the planner's units compile in a sixth less time. Only
# when htamp is the top project and the user gave no Release flags.
if(htamp_default_release_flags AND CMAKE_CXX_COMPILER_ID MATCHES "Clang"
   AND CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds." FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(HTAMP_INSTALL "Generate install rules" ${HTAMP_MASTER_PROJECT})
option(HTAMP_BUILD_TESTS "Build the Catch2 tests" ${HTAMP_MASTER_PROJECT})
option(HTAMP_BUILD_EXAMPLES "Build the examples and the command-line programs" ${HTAMP_MASTER_PROJECT})
option(HTAMP_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" OFF)
option(HTAMP_SANITIZE "Build tests with -fsanitize=address,undefined" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND HTAMP_MASTER_PROJECT)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# --- dependencies: Debian 12 packages, found with find_package, nothing vendored ---
# Eigen is the one dependency of htamp::core. The others are needed only by the components that use
# them: without urdfdom there is no htamp::urdf, without FCL and libccd no htamp::fcl, and
# htamp::humanoid needs all of them and nlohmann-json. A project that takes htamp with
# add_subdirectory and wants only the core may disable those packages (CMAKE_DISABLE_FIND_PACKAGE_<name>).
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()
find_package(Threads REQUIRED)  # core/workers.hpp (PlannerOptions::threads)
find_package(urdfdom QUIET)
find_package(fcl 0.7 QUIET)
find_package(ccd QUIET)
find_package(nlohmann_json 3.10 QUIET)

# --- the header-only library, one INTERFACE target per component ---
include(cmake/sources.cmake)  # HTAMP_COMPONENTS and HTAMP_HEADERS_<component>
set(htamp_deps_core Eigen3::Eigen Threads::Threads)
set(htamp_deps_urdf htamp_core urdfdom::urdfdom_model)
set(htamp_deps_fcl htamp_core fcl ccd)
set(htamp_deps_humanoid htamp_core htamp_urdf htamp_fcl nlohmann_json::nlohmann_json)
set(HTAMP_AVAILABLE_COMPONENTS core)
if(urdfdom_FOUND AND TARGET urdfdom::urdfdom_model)
  list(APPEND HTAMP_AVAILABLE_COMPONENTS urdf)
endif()
if(fcl_FOUND AND ccd_FOUND)
  list(APPEND HTAMP_AVAILABLE_COMPONENTS fcl)
endif()
if("urdf" IN_LIST HTAMP_AVAILABLE_COMPONENTS AND "fcl" IN_LIST HTAMP_AVAILABLE_COMPONENTS AND nlohmann_json_FOUND)
  list(APPEND HTAMP_AVAILABLE_COMPONENTS humanoid)
endif()
foreach(c IN LISTS HTAMP_AVAILABLE_COMPONENTS)
  add_library(htamp_${c} INTERFACE)
  add_library(htamp::${c} ALIAS htamp_${c})
  set_target_properties(htamp_${c} PROPERTIES EXPORT_NAME ${c})
  # The headers, and the `.ipp` files of their HTAMP_DECL definitions as a second set (installed
  # alike; not checked alone: a `.ipp` alone is the same unit as its header's check).
  set(htamp_hpp ${HTAMP_HEADERS_${c}})
  set(htamp_ipp ${HTAMP_HEADERS_${c}})
  list(FILTER htamp_hpp EXCLUDE REGEX "[.]ipp$")
  list(FILTER htamp_ipp INCLUDE REGEX "[.]ipp$")
  target_sources(htamp_${c} INTERFACE FILE_SET HEADERS BASE_DIRS include FILES ${htamp_hpp})
  if(htamp_ipp)
    target_sources(htamp_${c} INTERFACE FILE_SET definitions TYPE HEADERS BASE_DIRS include FILES ${htamp_ipp})
  endif()
  target_compile_features(htamp_${c} INTERFACE cxx_std_20)
  target_link_libraries(htamp_${c} INTERFACE ${htamp_deps_${c}})
endforeach()
if("humanoid" IN_LIST HTAMP_AVAILABLE_COMPONENTS)
  # Where the bundled robot data lives: the source tree when used in-tree, share/htamp once installed.
  # The environment variable HTAMP_DATA_DIR overrides both at run time (robots/detail/posture.hpp).
  target_compile_definitions(htamp_humanoid INTERFACE
    "$<BUILD_INTERFACE:HTAMP_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\">"
    "$<INSTALL_INTERFACE:HTAMP_DATA_DIR=\"$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/htamp\">")
  # htamp::htamp: everything (what the tools, examples and tests use).
  add_library(htamp INTERFACE)
  add_library(htamp::htamp ALIAS htamp)
  target_link_libraries(htamp INTERFACE htamp_humanoid)
elseif(HTAMP_MASTER_PROJECT)
  message(FATAL_ERROR "htamp: building htamp itself needs urdfdom, FCL, libccd and nlohmann-json "
                      "(scripts/install-deps installs them); found components: ${HTAMP_AVAILABLE_COMPONENTS}")
endif()

# Warnings for our own targets (never pushed onto consumers).
add_library(htamp_warnings INTERFACE)
target_compile_options(htamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wno-deprecated-declarations)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict / -Wstringop-overflow inside libstdc++'s own std::string operator+
  # at -O2 (GCC bugs 105329 and 105651), and the same inlined copy as -Warray-bounds and
  # -Wstringop-overread; they point into <bits/char_traits.h>, not at our code.
  target_compile_options(htamp_warnings INTERFACE -Wno-restrict -Wno-stringop-overflow -Wno-array-bounds
                         -Wno-stringop-overread)
endif()
if(HTAMP_SANITIZE)
  target_compile_options(htamp_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(htamp_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(HTAMP_BUILD_TESTS)
  foreach(c IN LISTS HTAMP_AVAILABLE_COMPONENTS)
    set_target_properties(htamp_${c} PROPERTIES VERIFY_INTERFACE_HEADER_SETS ON INTERFACE_HEADER_SETS_TO_VERIFY HEADERS)
  endforeach()
  enable_testing()
endif()
if(HTAMP_BUILD_EXAMPLES OR HTAMP_BUILD_TESTS OR HTAMP_BUILD_BENCHMARKS)
  # In this order: Ninja starts the ready units in the order of the build file, and the programs'
  # precompiled header (src/), the robots' unit and the planner's are the longest.
  add_subdirectory(src)              # htamp_compiled: heavy non-template functions, compiled once
  add_subdirectory(tools/instances)  # htamp_instances: what the programs below share, compiled once
endif()
if(HTAMP_BUILD_EXAMPLES)
  add_subdirectory(tools)  # htamp-plan and htamp-validate, into build/bin/
  add_subdirectory(examples)
endif()
if(HTAMP_BUILD_TESTS)
  add_subdirectory(tests)  # after tools/: some tests run the command-line programs
endif()
if(HTAMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# --- packaging: one export set per component, so that a consumer of htamp::core finds no FCL ---
if(HTAMP_INSTALL)
  set(HTAMP_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/htamp)
  foreach(c IN LISTS HTAMP_AVAILABLE_COMPONENTS)
    get_target_property(htamp_sets htamp_${c} INTERFACE_HEADER_SETS)
    set(htamp_set_args FILE_SET HEADERS)
    if("definitions" IN_LIST htamp_sets)
      list(APPEND htamp_set_args FILE_SET definitions)
    endif()
    install(TARGETS htamp_${c} EXPORT htamp-${c}-targets ${htamp_set_args})
    if(c STREQUAL "humanoid")
      install(TARGETS htamp EXPORT htamp-${c}-targets)
    endif()
    install(EXPORT htamp-${c}-targets NAMESPACE htamp:: DESTINATION ${HTAMP_CMAKE_DIR})
  endforeach()
  if("humanoid" IN_LIST HTAMP_AVAILABLE_COMPONENTS)
    install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/htamp)
  endif()
  configure_package_config_file(cmake/htamp-config.cmake.in
      ${PROJECT_BINARY_DIR}/htamp-config.cmake INSTALL_DESTINATION ${HTAMP_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/htamp-config-version.cmake
      COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/htamp-config.cmake
                ${PROJECT_BINARY_DIR}/htamp-config-version.cmake
          DESTINATION ${HTAMP_CMAKE_DIR})
endif()
