#pragma once
// A boolean Gilbert-Johnson-Keerthi test for any two placed shapes through their support
// functions: what collision::exact uses when a convex hull is involved, so that the FCL-free
// backend handles hulls too. No allocation, no contacts.
//
// The test grows a simplex of points of the Minkowski difference A - B toward the origin. It
// answers "separated" as soon as a support point fails to pass the origin along the search
// direction, which is a proof; "intersecting" when the simplex encloses the origin. A pair that
// touches (or nearly) may not settle: after max_iterations it counts as intersecting, so the
// test can report a hit within round-off of touching, never miss one.

#include <array>
#include <cmath>

#include "htamp/collision/convex.hpp"
#include "htamp/collision/placed_shape.hpp"

namespace htamp::collision::gjk {

inline constexpr int max_iterations = 64;

/// The point of `s` farthest along `d` (world coordinates).
inline Vector3 support(const PlacedShape& s, const Vector3& d) noexcept {
  switch (s.kind) {
    case ShapeKind::Box: {
      const Vector3 l = s.R.transpose() * d;
      const Vector3 c(l.x() >= 0 ? s.half.x() : -s.half.x(), l.y() >= 0 ? s.half.y() : -s.half.y(),
                      l.z() >= 0 ? s.half.z() : -s.half.z());
      return s.p + s.R * c;
    }
    case ShapeKind::Sphere: {
      const double n = d.norm();
      return n > 0 ? Vector3(s.p + (s.radius / n) * d) : s.p;
    }
    case ShapeKind::Capsule: {
      const Vector3 a = s.R.col(2);
      const Vector3 c = s.p + (a.dot(d) >= 0 ? s.half_length : -s.half_length) * a;
      const double n = d.norm();
      return n > 0 ? Vector3(c + (s.radius / n) * d) : c;
    }
    case ShapeKind::Cylinder: {
      const Vector3 a = s.R.col(2);
      const Vector3 c = s.p + (a.dot(d) >= 0 ? s.half_length : -s.half_length) * a;
      const Vector3 r = d - a.dot(d) * a;  // the rim point lies along d's part across the axis
      const double n = r.norm();
      return n > 0 ? Vector3(c + (s.radius / n) * r) : c;
    }
    case ShapeKind::Convex: break;
  }
  const Vector3 l = s.R.transpose() * d;
  const auto& v = s.hull->vertices;
  std::size_t best = 0;
  double best_dot = v[0].dot(l);
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double x = v[i].dot(l);
    if (x > best_dot) {
      best_dot = x;
      best = i;
    }
  }
  return s.p + s.R * v[best];
}

namespace detail {

/// The simplex, newest point first, and the next search direction.
struct Simplex {
  std::array<Vector3, 4> p;
  int n = 0;
};

inline Vector3 triple(const Vector3& a, const Vector3& b, const Vector3& c) noexcept {
  return a.cross(b).cross(c);
}

/// Reduces the simplex to the feature nearest the origin and sets the direction toward it;
/// true when the origin is enclosed (or on the simplex).
inline bool line(Simplex& s, Vector3& d) noexcept {
  const Vector3 a = s.p[0], b = s.p[1];
  const Vector3 ab = b - a, ao = -a;
  if (ab.dot(ao) > 0) {
    d = triple(ab, ao, ab);
    return d.squaredNorm() == 0.0;  // the origin is on the segment
  }
  s.n = 1;
  d = ao;
  return false;
}

inline bool triangle(Simplex& s, Vector3& d) noexcept {
  const Vector3 a = s.p[0], b = s.p[1], c = s.p[2];
  const Vector3 ab = b - a, ac = c - a, ao = -a;
  const Vector3 abc = ab.cross(ac);
  if (abc.cross(ac).dot(ao) > 0) {
    if (ac.dot(ao) > 0) {
      s.p = {a, c, Vector3::Zero(), Vector3::Zero()};
      s.n = 2;
      d = triple(ac, ao, ac);
      return d.squaredNorm() == 0.0;
    }
    s.p = {a, b, Vector3::Zero(), Vector3::Zero()};
    s.n = 2;
    return line(s, d);
  }
  if (ab.cross(abc).dot(ao) > 0) {
    s.p = {a, b, Vector3::Zero(), Vector3::Zero()};
    s.n = 2;
    return line(s, d);
  }
  const double side = abc.dot(ao);
  if (side > 0) {
    d = abc;
  } else if (side < 0) {
    s.p = {a, c, b, Vector3::Zero()};
    d = -abc;
  } else {
    return true;  // the origin lies in the triangle
  }
  return false;
}

inline bool tetrahedron(Simplex& s, Vector3& d) noexcept {
  const Vector3 a = s.p[0], b = s.p[1], c = s.p[2], e = s.p[3];
  const Vector3 ao = -a;
  // Faces through the newest point, normals outward (the old triangle b c e faces a).
  if ((b - a).cross(c - a).dot(ao) > 0) {
    s.p = {a, b, c, Vector3::Zero()};
    s.n = 3;
    return triangle(s, d);
  }
  if ((c - a).cross(e - a).dot(ao) > 0) {
    s.p = {a, c, e, Vector3::Zero()};
    s.n = 3;
    return triangle(s, d);
  }
  if ((e - a).cross(b - a).dot(ao) > 0) {
    s.p = {a, e, b, Vector3::Zero()};
    s.n = 3;
    return triangle(s, d);
  }
  return true;
}

}  // namespace detail

/// True when the two placed shapes share a point (see the header for the touching case).
inline bool intersect(const PlacedShape& a, const PlacedShape& b) noexcept {
  const auto minkowski = [&](const Vector3& d) { return Vector3(support(a, d) - support(b, -d)); };
  Vector3 d = 0.5 * ((b.aabb.lo + b.aabb.hi) - (a.aabb.lo + a.aabb.hi));
  if (d.squaredNorm() == 0.0) d = Vector3::UnitX();
  detail::Simplex s;
  s.p[0] = minkowski(d);
  s.n = 1;
  d = -s.p[0];
  for (int it = 0; it < max_iterations; ++it) {
    if (d.squaredNorm() == 0.0) return true;  // the origin is a simplex point
    const Vector3 w = minkowski(d);
    if (w.dot(d) < 0) return false;  // a separating plane: nothing of A - B passes the origin along d
    for (int k = s.n; k > 0; --k) s.p[static_cast<std::size_t>(k)] = s.p[static_cast<std::size_t>(k - 1)];
    s.p[0] = w;
    ++s.n;
    bool enclosed = false;
    switch (s.n) {
      case 2: enclosed = detail::line(s, d); break;
      case 3: enclosed = detail::triangle(s, d); break;
      default: enclosed = detail::tetrahedron(s, d); break;
    }
    if (enclosed) return true;
  }
  return true;
}

}  // namespace htamp::collision::gjk
