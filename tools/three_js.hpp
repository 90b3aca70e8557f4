#pragma once
// three.js r111 (Debian's libjs-three), embedded at build time (tools/viewer/three_js.cmake) for
// the replay pages of htamp-plan --html and htamp-view.

#include <string_view>

extern const char htamp_three_js[];
extern const unsigned long htamp_three_js_size;

namespace htamp::tools {

inline std::string_view three_js() { return {htamp_three_js, htamp_three_js_size}; }

}  // namespace htamp::tools
