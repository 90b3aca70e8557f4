# A downstream project that wants only htamp's core (kinematics, constraints, IK, planning, HBF, the
# collision concepts and the primitive backend): Eigen and the standard library, no FCL, urdfdom,
# libccd or nlohmann-json. tests/install/run configures it with those packages disabled.
cmake_minimum_required(VERSION 3.25)
project(htamp_core_consumer LANGUAGES CXX)
set(HTAMP_CONSUMER_MODE "installed" CACHE STRING "installed or subdirectory")
if(HTAMP_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${HTAMP_SOURCE_DIR} htamp EXCLUDE_FROM_ALL)
else()
  find_package(htamp CONFIG REQUIRED COMPONENTS core)
endif()
foreach(absent htamp::urdf htamp::fcl htamp::humanoid)
  if(TARGET ${absent})
    message(FATAL_ERROR "core consumer: ${absent} exists although its packages are disabled")
  endif()
endforeach()
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE htamp::core)
