#pragma once
// A shape with its world placement, pre-digested for the narrow phase: half extents, rotation,
// centre and world AABB. Backends build one per query shape and keep one per world object.

#include <algorithm>
#include <cmath>

#include "htamp/collision/shapes.hpp"

namespace htamp::collision {

/// Axis-aligned bounding box [lo, hi] in world coordinates.
struct Aabb {
  Vector3 lo = Vector3::Zero(), hi = Vector3::Zero();
};

/// Closed-interval overlap: touching boxes overlap (touching shapes count as colliding).
inline bool overlaps(const Aabb& a, const Aabb& b) noexcept {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() &&
         b.lo.y() <= a.hi.y() && a.lo.z() <= b.hi.z() && b.lo.z() <= a.hi.z();
}

/// Euclidean distance between two AABBs (0 when they overlap): a lower bound on shape distance.
inline double distance(const Aabb& a, const Aabb& b) noexcept {
  const Vector3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

struct PlacedShape {
  ShapeKind kind = ShapeKind::Box;
  /// Box: half extents. Sphere: (r, r, r). Capsule, cylinder: (r, r, length / 2). Convex: the
  /// half extents of its vertices' box in its own frame.
  Vector3 half = Vector3::Zero();
  double radius = 0;       ///< sphere, capsule, cylinder radius; 0 for a box
  double half_length = 0;  ///< capsule, cylinder: half of the length along local z
  const ConvexHull* hull = nullptr;  ///< convex only; the Shape it was placed from owns it
  Matrix3 R = Matrix3::Identity();  ///< world_R_shape
  Vector3 p = Vector3::Zero();      ///< world position of the shape's centre (a hull's frame origin)
  Aabb aabb;

  Isometry3 world_T_shape() const {
    Isometry3 T = Isometry3::Identity();
    T.linear() = R;
    T.translation() = p;
    return T;
  }
  /// Capsule/cylinder axis end points in world coordinates.
  Vector3 axis_start() const { return p - half_length * R.col(2); }
  Vector3 axis_end() const { return p + half_length * R.col(2); }
};

/// Places `s` at `world_T_shape` and computes its world AABB (tight for every primitive; for a hull,
/// the world box around its own bounding box). The placed shape of a hull points at the hull: keep
/// the Shape alive while it is used.
inline PlacedShape place(const Shape& s, const Matrix3& R, const Vector3& p) noexcept {
  PlacedShape out;
  out.kind = kind_of(s);
  out.R = R;
  out.p = p;
  Vector3 ext = Vector3::Zero();  // AABB half widths
  switch (out.kind) {
    case ShapeKind::Box: {
      out.half = std::get<Box>(s).half_extents();
      ext = R.cwiseAbs() * out.half;
      break;
    }
    case ShapeKind::Sphere: {
      out.radius = std::get<Sphere>(s).radius;
      out.half = Vector3::Constant(out.radius);
      ext = out.half;
      break;
    }
    case ShapeKind::Capsule: {
      const Capsule& c = std::get<Capsule>(s);
      out.radius = c.radius;
      out.half_length = 0.5 * c.length;
      out.half = Vector3(c.radius, c.radius, out.half_length);
      ext = out.half_length * R.col(2).cwiseAbs() + Vector3::Constant(c.radius);
      break;
    }
    case ShapeKind::Cylinder: {
      const Cylinder& c = std::get<Cylinder>(s);
      out.radius = c.radius;
      out.half_length = 0.5 * c.length;
      out.half = Vector3(c.radius, c.radius, out.half_length);
      // A disc of radius r with normal a spans r * sqrt(1 - a_i^2) along world axis i.
      const Vector3 a = R.col(2);
      for (int i = 0; i < 3; ++i)
        ext[i] = out.half_length * std::abs(a[i]) +
                 c.radius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      break;
    }
    case ShapeKind::Convex: {
      const ConvexHull& h = *std::get<Convex>(s).hull;
      out.hull = &h;
      out.half = h.aabb_half;
      const Vector3 c = p + R * h.aabb_centre;
      ext = R.cwiseAbs() * h.aabb_half;
      out.aabb.lo = c - ext;
      out.aabb.hi = c + ext;
      return out;
    }
  }
  out.aabb.lo = p - ext;
  out.aabb.hi = p + ext;
  return out;
}

inline PlacedShape place(const Shape& s, const Isometry3& world_T_shape) noexcept {
  return place(s, world_T_shape.linear(), world_T_shape.translation());
}

}  // namespace htamp::collision
