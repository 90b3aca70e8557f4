#pragma once
// PrimitiveBackend: boxes, spheres and capsules with exact closed-form tests, convex hulls by
// htamp's GJK (collision/gjk.hpp), and no FCL.
// Cylinders are tested as the capsule of the same radius and length (which contains them), so a
// cylinder can give a false hit near its rims, never a missed one.

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/engine.hpp"
#include "htamp/collision/exact.hpp"

namespace htamp::backends {

struct PrimitiveNarrowphase {
  static constexpr bool supports_distance = false;
  bool intersect(const collision::PlacedShape& a, const collision::PlacedShape& b) const noexcept {
    return collision::exact::intersect(a, b);
  }
};

/// The FCL-free model of collision::collision_backend. All queries allocation-free and safe to run
/// concurrently on one object. No distance query.
class PrimitiveBackend : public collision::ShapeEngine<PrimitiveNarrowphase> {
 public:
  using ShapeEngine::ShapeEngine;
};

static_assert(collision::collision_backend<PrimitiveBackend>);
static_assert(!collision::distance_collision_backend<PrimitiveBackend>);

}  // namespace htamp::backends
