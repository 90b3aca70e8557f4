# The public headers of htamp, by component (docs/architecture.md has the folder-to-component table).
# Globbed with CONFIGURE_DEPENDS so that a new header is picked up by the next build; detail/ headers
# are part of their component's set (installed) but private by rule.
#   core      Eigen and the standard library only
#   urdf      URDF loading through urdfdom
#   fcl       the FCL collision backend
#   humanoid  walking, the humanoid domain, the bundled robots and the file formats
set(HTAMP_COMPONENTS core urdf fcl humanoid)
set(htamp_include ${CMAKE_CURRENT_SOURCE_DIR}/include/htamp)
file(GLOB_RECURSE HTAMP_HEADERS_core CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${htamp_include}/core/*.hpp ${htamp_include}/kinematics/*.hpp ${htamp_include}/constraints/*.hpp
     ${htamp_include}/ik/*.hpp ${htamp_include}/planning/*.hpp ${htamp_include}/task/*.hpp
     ${htamp_include}/collision/*.hpp ${htamp_include}/backends/primitive/*.hpp)
list(APPEND HTAMP_HEADERS_core include/htamp/config.hpp include/htamp/version.hpp)
set(HTAMP_HEADERS_urdf include/htamp/kinematics/urdf.hpp include/htamp/collision/urdf.hpp
    include/htamp/ik/limb/chain_urdf.hpp)
list(REMOVE_ITEM HTAMP_HEADERS_core ${HTAMP_HEADERS_urdf})
file(GLOB_RECURSE HTAMP_HEADERS_fcl CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${htamp_include}/backends/fcl/*.hpp)
file(GLOB_RECURSE HTAMP_HEADERS_humanoid CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${htamp_include}/walking/*.hpp ${htamp_include}/humanoid/*.hpp ${htamp_include}/robots/*.hpp
     ${htamp_include}/io/*.hpp)
list(APPEND HTAMP_HEADERS_humanoid include/htamp/htamp.hpp)

# Every header is in exactly one component.
file(GLOB_RECURSE htamp_all_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${htamp_include}/*.hpp)
set(htamp_assigned)
foreach(c IN LISTS HTAMP_COMPONENTS)
  list(APPEND htamp_assigned ${HTAMP_HEADERS_${c}})
endforeach()
list(REMOVE_ITEM htamp_all_headers ${htamp_assigned})
if(htamp_all_headers)
  message(FATAL_ERROR "htamp: headers in no component (cmake/sources.cmake): ${htamp_all_headers}")
endif()
