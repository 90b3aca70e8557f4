#pragma once
// Convex hulls as collision shapes: a link's mesh replaced by the convex hull of its points. The
// hull is immutable and shared: every copy of a RobotGeometry or a backend points at the same
// vertices. Reading a hull file: collision/qhull_file.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"

namespace htamp::collision {

/// The vertices and triangular faces of a convex polytope, in its own frame, with its bounding box.
/// Built by make_convex_hull, which checks it; faces index `vertices`.
struct ConvexHull {
  std::vector<Vector3> vertices;
  std::vector<std::array<int, 3>> faces;
  Vector3 aabb_centre = Vector3::Zero();  ///< of the vertices, in the hull's frame
  Vector3 aabb_half = Vector3::Zero();
  double radius = 0;  ///< the largest |vertex|: the bounding sphere about the hull's origin
};

/// A convex hull shape. Copies share the hull.
struct Convex {
  std::shared_ptr<const ConvexHull> hull;
};

/// A hull from its faces over `points`: keeps the points the faces use (qhull lists interior points
/// too) and renumbers the faces. Throws htamp::Error, starting with `what`, on an index out of
/// range, a non-finite point, fewer than 4 vertices or a flat hull.
HTAMP_DECL Convex make_convex_hull(const std::vector<Vector3>& points,
                                   const std::vector<std::array<int, 3>>& faces, const std::string& what);

}  // namespace htamp::collision

#if HTAMP_HEADER_ONLY
#include "htamp/collision/convex.ipp"
#endif
