#pragma once
// Reading a convex hull from a text file in qhull's `o` output format.

#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/collision/convex.hpp"
#include "htamp/config.hpp"

namespace htamp::collision {

/// Reads a hull written by qhull's `o` output, as robot descriptions ship them (`<link>-ch.txt`): a line
/// with the dimension 3, a line "V F E", V lines "x y z", then F lines "3 i j k"; what follows
/// (qhull's own summary) is ignored. Throws htamp::Error naming the file and what is wrong.
inline Convex read_qhull_hull(const std::string& path) {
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
