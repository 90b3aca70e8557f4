#pragma once
// FclBackend: the FCL 0.7 (libccd) model of collision::collision_backend.
//
// Pair policy (measured, see docs/collision.md): FCL's box-box test (ODE's boxBox2) computes up
// to 4 contact points and fills a heap vector even when no contact is asked for, and FCL's GJK
// path allocates its libccd support objects on every call. So by default, every pair among box,
// sphere and capsule goes to htamp's exact closed-form tests (collision/exact.hpp: separating
// axes for box-box), and FCL's libccd GJK solver handles what they cannot do exactly: any pair
// with a cylinder or a convex hull (as fcl::Convex, built once per hull by prepare()), and the
// distance query. FclPairPolicy::FclOnly sends every pair to FCL, for comparison and
// cross-checking.
//
// Thread safety: queries are const and share no mutable state; libccd is re-entrant.
// Allocation: none, except pairs that reach FCL's GJK (cylinders, hulls, distance, FclOnly), where FCL
// itself news and deletes its support objects.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/engine.hpp"
#include "htamp/collision/exact.hpp"

namespace htamp::backends {

enum class FclPairPolicy : std::uint8_t {
  Fastest,  ///< htamp's exact tests for box/sphere/capsule pairs, FCL for cylinders (default)
  FclOnly,  ///< every pair through FCL's GJKSolver_libccd (box-box: FCL's boxBox2)
};

struct FclBackendParams {
  FclPairPolicy pairs = FclPairPolicy::Fastest;
  /// When set, counts the pair tests and distance queries that reach FCL (relaxed increments;
  /// shared by every copy of the backend, so it may be read after planning in copies).
  std::atomic<std::uint64_t>* fcl_calls = nullptr;
};

/// The narrow phase of FclBackend. Also usable alone on placed shapes (benchmarks, tests).
class FclNarrowphase {
  using FclConvex = fcl::Convex<double>;

  /// FCL's form of a hull: its vertices, its faces as FCL lists them (count, then indices) and
  /// the vertex adjacency FCL's constructor computes, which is why it is built once.
  static std::shared_ptr<const FclConvex> to_fcl(const collision::ConvexHull& h) {
    auto vertices = std::make_shared<std::vector<Vector3>>(h.vertices);
    auto faces = std::make_shared<std::vector<int>>();
    faces->reserve(4 * h.faces.size());
    for (const auto& f : h.faces) faces->insert(faces->end(), {3, f[0], f[1], f[2]});
    return std::make_shared<const FclConvex>(vertices, static_cast<int>(h.faces.size()), faces);
  }

  // Primitive FCL shapes are cheap to build (no heap); building them per test keeps the world
  // FCL-free.
  template <class F>
  auto with_fcl_shape(const collision::PlacedShape& s, F&& f) const {
    using collision::ShapeKind;
    switch (s.kind) {
      case ShapeKind::Box: return f(fcl::Box<double>(2.0 * s.half));
      case ShapeKind::Sphere: return f(fcl::Sphere<double>(s.radius));
      case ShapeKind::Capsule: return f(fcl::Capsule<double>(s.radius, 2.0 * s.half_length));
      case ShapeKind::Convex: {
        for (const auto& [hull, convex] : convex_)
          if (hull.get() == s.hull) return f(*convex);
        const auto built = to_fcl(*s.hull);  // slow: a hull that was never prepared
        return f(*built);
      }
      case ShapeKind::Cylinder: break;
    }
    return f(fcl::Cylinder<double>(s.radius, 2.0 * s.half_length));
  }

 public:
  static constexpr bool supports_distance = true;

  FclNarrowphase() = default;
  explicit FclNarrowphase(FclBackendParams p) : params_(p) {}
  const FclBackendParams& params() const noexcept { return params_; }

  /// Builds FCL's form of a convex hull once (the engine calls this with every shape it is given).
  void prepare(const collision::Shape& s) {
    const auto* c = std::get_if<collision::Convex>(&s);
    if (!c || !c->hull) return;
    for (const auto& entry : convex_)
      if (entry.first == c->hull) return;
    convex_.emplace_back(c->hull, to_fcl(*c->hull));
  }

  bool intersect(const collision::PlacedShape& a, const collision::PlacedShape& b) const {
    using collision::ShapeKind;
    const auto exact = [](ShapeKind k) { return k != ShapeKind::Cylinder && k != ShapeKind::Convex; };
    if (params_.pairs == FclPairPolicy::Fastest && exact(a.kind) && exact(b.kind))
      return collision::exact::intersect(a, b);
    return fcl_intersect(a, b);
  }

  /// Through FCL whatever the policy: GJKSolver_libccd::shapeIntersect without contacts.
  bool fcl_intersect(const collision::PlacedShape& a, const collision::PlacedShape& b) const {
    if (params_.fcl_calls) params_.fcl_calls->fetch_add(1, std::memory_order_relaxed);
    const Isometry3 Ta = a.world_T_shape(), Tb = b.world_T_shape();
    return with_fcl_shape(a, [&](const auto& sa) {
      return with_fcl_shape(b, [&](const auto& sb) {
        return solver_.shapeIntersect(sa, Ta, sb, Tb, nullptr);
      });
    });
  }

  /// Euclidean distance by FCL (libccd GJK, or FCL's closed form for sphere pairs); 0 on contact.
  double distance(const collision::PlacedShape& a, const collision::PlacedShape& b) const {
    if (params_.fcl_calls) params_.fcl_calls->fetch_add(1, std::memory_order_relaxed);
    const Isometry3 Ta = a.world_T_shape(), Tb = b.world_T_shape();
    return with_fcl_shape(a, [&](const auto& sa) {
      return with_fcl_shape(b, [&](const auto& sb) {
        double d = 0;
        const bool separated = solver_.shapeDistance(sa, Ta, sb, Tb, &d, nullptr, nullptr);
        return separated ? std::max(d, 0.0) : 0.0;
      });
    });
  }

 private:
  FclBackendParams params_{};
  // The hulls prepared so far with their FCL form (the hull is kept alive, so its address stays
  // its key). Copies of the narrow phase share the immutable FCL shapes.
  std::vector<std::pair<std::shared_ptr<const collision::ConvexHull>, std::shared_ptr<const FclConvex>>> convex_;
  fcl::detail::GJKSolver_libccd<double> solver_{};
};

/// The FCL model of collision::collision_backend, with the distance query.
class FclBackend : public collision::ShapeEngine<FclNarrowphase> {
 public:
  FclBackend() = default;
  explicit FclBackend(FclBackendParams p) : ShapeEngine(FclNarrowphase(p)) {}
};

static_assert(collision::collision_backend<FclBackend>);
static_assert(collision::distance_collision_backend<FclBackend>);

}  // namespace htamp::backends
