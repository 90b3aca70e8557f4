#pragma once
// Text inside the SVG storyboard and the HTML replay page: one escape for both (XML's five
// entities, which HTML5 reads too).

#include <string>
#include <string_view>

namespace htamp::io::detail {

inline std::string xml_escape(std::string_view in) {
  std::string out;
  for (char c : in) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace htamp::io::detail
