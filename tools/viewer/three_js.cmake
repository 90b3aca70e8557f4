# three.js r111 from Debian's libjs-three, embedded into the tools at build time (the static
# library htamp_three_js: htamp_three_js[] and htamp_three_js_size, see tools/three_js.hpp), so
# that the replay pages they write need no file at run time and load nothing.
find_file(HTAMP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "three.js r111 (Debian package libjs-three), embedded into the replay pages")
if(NOT HTAMP_THREE_JS)
  message(FATAL_ERROR "three.min.js not found in /usr/share/javascript/three: install the Debian package "
                      "libjs-three (scripts/install-deps does), or set HTAMP_THREE_JS to its path")
endif()
set(three_cpp ${CMAKE_CURRENT_BINARY_DIR}/three_js.cpp)
add_custom_command(OUTPUT ${three_cpp}
                   COMMAND ${CMAKE_COMMAND} -DINPUT=${HTAMP_THREE_JS} -DOUTPUT=${three_cpp} -DNAME=htamp_three_js
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_file.cmake
                   DEPENDS ${HTAMP_THREE_JS} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_file.cmake
                   COMMENT "Embedding three.js (${HTAMP_THREE_JS})" VERBATIM)
add_library(htamp_three_js STATIC ${three_cpp})
set_source_files_properties(${three_cpp} PROPERTIES COMPILE_OPTIONS "-O0;-g0")
