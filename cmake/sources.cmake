# The public headers of htamp, by component (docs/architecture.md has the folder-to-component table).
# Globbed with CONFIGURE_DEPENDS so that a new header is picked up by the next build; detail/ headers
# are part of their component's set (installed) but private by rule, and so is each `.ipp` (the
# definitions of its header's HTAMP_DECL functions, config.hpp).
#   core      Eigen and the standard library only
#   urdf      URDF loading through urdfdom
#   fcl       the FCL collision backend
#   humanoid  walking, the humanoid domain, the bundled robots and the file formats
set(HTAMP_COMPONENTS core urdf fcl humanoid)
set(htamp_include ${CMAKE_CURRENT_SOURCE_DIR}/include/htamp)
# Each folder's headers and their `.ipp` files.
function(htamp_glob_folders out)
  set(globs)
  foreach(folder IN LISTS ARGN)
    list(APPEND globs ${htamp_include}/${folder}/*.hpp ${htamp_include}/${folder}/*.ipp)
  endforeach()
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${globs})
  set(${out} ${files} PARENT_SCOPE)
endfunction()
htamp_glob_folders(HTAMP_HEADERS_core core kinematics constraints ik planning task collision backends/primitive)
list(APPEND HTAMP_HEADERS_core include/htamp/config.hpp include/htamp/version.hpp)
file(GLOB HTAMP_HEADERS_urdf CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${htamp_include}/kinematics/urdf.hpp ${htamp_include}/kinematics/urdf.ipp
     ${htamp_include}/collision/urdf.hpp ${htamp_include}/collision/urdf.ipp
     ${htamp_include}/ik/limb/chain_urdf.hpp ${htamp_include}/ik/limb/chain_urdf.ipp)
list(REMOVE_ITEM HTAMP_HEADERS_core ${HTAMP_HEADERS_urdf})
htamp_glob_folders(HTAMP_HEADERS_fcl backends/fcl)
htamp_glob_folders(HTAMP_HEADERS_humanoid walking humanoid robots io)
list(APPEND HTAMP_HEADERS_humanoid include/htamp/htamp.hpp)

# Every header is in exactly one component.
file(GLOB_RECURSE htamp_all_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${htamp_include}/*.hpp
     ${htamp_include}/*.ipp)
set(htamp_assigned)
foreach(c IN LISTS HTAMP_COMPONENTS)
  list(APPEND htamp_assigned ${HTAMP_HEADERS_${c}})
endforeach()
list(REMOVE_ITEM htamp_all_headers ${htamp_assigned})
if(htamp_all_headers)
  message(FATAL_ERROR "htamp: headers in no component (cmake/sources.cmake): ${htamp_all_headers}")
endif()
