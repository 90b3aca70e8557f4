#pragma once
// The definitions of collision/qhull_file.hpp's HTAMP_DECL functions (config.hpp: inline through
// the
// header, or compiled once by src/robots.cpp).
#include "htamp/collision/qhull_file.hpp"

#include <fstream>
#include <sstream>

namespace htamp::collision {

HTAMP_DECL Convex read_qhull_hull(const std::string& path) {
  std::ifstream in(path);
  HTAMP_CHECK(in.good(), path + ": cannot open the convex hull file");
  const auto line_of = [&](std::size_t& number) {
    std::string line;
    HTAMP_CHECK(static_cast<bool>(std::getline(in, line)), path + ": ends early, at line " + std::to_string(number + 1));
    ++number;
    return line;
  };
  std::size_t number = 0;
  int dim = 0;
  std::istringstream(line_of(number)) >> dim;
  HTAMP_CHECK(dim == 3, path + ":1: expected the dimension 3");
  long long v = -1, f = -1;
  std::istringstream(line_of(number)) >> v >> f;
  HTAMP_CHECK(v >= 4 && f >= 4 && v <= 1000000 && f <= 1000000, path + ":2: expected \"V F E\" with V and F in [4, 1e6]");
  std::vector<Vector3> points(static_cast<std::size_t>(v));
  for (auto& p : points) {
    std::istringstream s(line_of(number));
    HTAMP_CHECK(static_cast<bool>(s >> p.x() >> p.y() >> p.z()), path + ":" + std::to_string(number) + ": expected a point \"x y z\"");
  }
  std::vector<std::array<int, 3>> faces(static_cast<std::size_t>(f));
  for (auto& t : faces) {
    std::istringstream s(line_of(number));
    int k = 0;
    HTAMP_CHECK(static_cast<bool>(s >> k >> t[0] >> t[1] >> t[2]) && k == 3,
                path + ":" + std::to_string(number) + ": expected a triangle \"3 i j k\"");
  }
  return make_convex_hull(points, faces, path);
}

}  // namespace htamp::collision
