#pragma once
// The definitions of collision/convex.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp).
#include "htamp/collision/convex.hpp"

namespace htamp::collision {

HTAMP_DECL Convex make_convex_hull(const std::vector<Vector3>& points,
                                   const std::vector<std::array<int, 3>>& faces, const std::string& what) {
  auto h = std::make_shared<ConvexHull>();
  std::vector<int> renumber(points.size(), -1);
  for (const auto& f : faces) {
    std::array<int, 3> g{};
    for (int k = 0; k < 3; ++k) {
      const int i = f[static_cast<std::size_t>(k)];
      HTAMP_CHECK(i >= 0 && static_cast<std::size_t>(i) < points.size(),
                  what + ": face index " + std::to_string(i) + " out of range (" +
                      std::to_string(points.size()) + " points)");
      const auto u = static_cast<std::size_t>(i);
      if (renumber[u] < 0) {
        HTAMP_CHECK(points[u].allFinite(), what + ": point " + std::to_string(i) + " is not finite");
        renumber[u] = static_cast<int>(h->vertices.size());
        h->vertices.push_back(points[u]);
      }
      g[static_cast<std::size_t>(k)] = renumber[u];
    }
    h->faces.push_back(g);
  }
  HTAMP_CHECK(h->vertices.size() >= 4, what + ": a convex hull needs at least 4 vertices, the faces use " +
                                           std::to_string(h->vertices.size()));
  // Faces counter-clockwise seen from outside (qhull does not promise an order): each normal
  // points away from the vertices' mean, an interior point of a convex hull.
  Vector3 mean = Vector3::Zero();
  for (const Vector3& v : h->vertices) mean += v;
  mean /= static_cast<double>(h->vertices.size());
  for (auto& f : h->faces) {
    const Vector3& a = h->vertices[static_cast<std::size_t>(f[0])];
    const Vector3 n = (h->vertices[static_cast<std::size_t>(f[1])] - a).cross(h->vertices[static_cast<std::size_t>(f[2])] - a);
    if (n.dot(a - mean) < 0) std::swap(f[1], f[2]);
  }
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vector3& v : h->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    h->radius = std::max(h->radius, v.norm());
  }
  h->aabb_centre = 0.5 * (lo + hi);
  h->aabb_half = 0.5 * (hi - lo);
  HTAMP_CHECK((h->aabb_half.array() > 1e-6).all(), what + ": the hull is flat (thinner than 2 um)");
  return Convex{std::move(h)};
}

}  // namespace htamp::collision
