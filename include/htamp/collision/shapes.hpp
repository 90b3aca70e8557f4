#pragma once
// Collision shapes as plain value types. Sizes are FULL extents, as in URDF and FCL:
// Box{{0.6, 0.8, 1.8}} is the 0.6 x 0.8 x 1.8 m walking volume. Every primitive is centred on its
// own frame; capsules and cylinders run along their local z axis; a convex hull's vertices are
// given in its frame (collision/convex.hpp).

#include <cmath>
#include <cstdint>
#include <variant>

#include "htamp/collision/convex.hpp"
#include "htamp/config.hpp"
#include "htamp/core/types.hpp"

namespace htamp::collision {

/// A box of full side lengths `size` (x, y, z), centred on its frame.
struct Box {
  Vector3 size = Vector3::Ones();
  Vector3 half_extents() const { return 0.5 * size; }
  static Box from_half_extents(const Vector3& h) { return Box{2.0 * h}; }
};

/// A sphere of radius `radius`, centred on its frame.
struct Sphere {
  double radius = 0.5;
};

/// The set of points within `radius` of the segment from z = -length/2 to z = +length/2
/// (FCL's convention: `length` is the straight part only, the total extent is length + 2 radius).
struct Capsule {
  double radius = 0.5;
  double length = 1.0;
};

/// A solid cylinder of radius `radius` and full height `length` along local z (URDF, FCL).
struct Cylinder {
  double radius = 0.5;
  double length = 1.0;
};

/// Any of the shapes. The index order is ShapeKind's order.
using Shape = std::variant<Box, Sphere, Capsule, Cylinder, Convex>;

enum class ShapeKind : std::uint8_t { Box = 0, Sphere = 1, Capsule = 2, Cylinder = 3, Convex = 4 };

inline ShapeKind kind_of(const Shape& s) noexcept { return static_cast<ShapeKind>(s.index()); }

/// True when every size is finite and > 0 (a capsule's length may be 0: a sphere); a hull must be
/// set (make_convex_hull checks the rest).
inline bool is_valid(const Shape& s) noexcept {
  struct V {
    bool operator()(const Box& b) const { return b.size.allFinite() && (b.size.array() > 0).all(); }
    bool operator()(const Sphere& x) const { return std::isfinite(x.radius) && x.radius > 0; }
    bool operator()(const Capsule& c) const {
      return std::isfinite(c.radius) && c.radius > 0 && std::isfinite(c.length) && c.length >= 0;
    }
    bool operator()(const Cylinder& c) const {
      return std::isfinite(c.radius) && c.radius > 0 && std::isfinite(c.length) && c.length > 0;
    }
    bool operator()(const Convex& c) const { return c.hull != nullptr && !c.hull->vertices.empty(); }
  };
  return std::visit(V{}, s);
}

/// Radius of the smallest sphere about the shape's origin that contains it.
inline double bounding_radius(const Shape& s) noexcept {
  struct V {
    double operator()(const Box& b) const { return 0.5 * b.size.norm(); }
    double operator()(const Sphere& x) const { return x.radius; }
    double operator()(const Capsule& c) const { return 0.5 * c.length + c.radius; }
    double operator()(const Cylinder& c) const { return std::hypot(0.5 * c.length, c.radius); }
    double operator()(const Convex& c) const { return c.hull->radius; }
  };
  return std::visit(V{}, s);
}

}  // namespace htamp::collision
