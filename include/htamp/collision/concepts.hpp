#pragma once
// The contract every collision backend meets. Generic code (walking, robot glue) includes this
// header and the value types it names, never a backend.

#include <concepts>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

#include "htamp/collision/link_geometry.hpp"
#include "htamp/collision/shapes.hpp"
#include "htamp/collision/world.hpp"

namespace htamp::collision {

/// Opt-in tag: a backend declares `using htamp_concept = htamp::collision::collision_backend_tag;`
/// to promise the semantic requirements below, which syntax alone cannot show.
struct collision_backend_tag {};

/// \brief A world of rigid objects, the robot's link geometry and a held object, with boolean
///        collision queries.
///
/// Semantic requirements (not compiler-checked):
///  1. Shapes intersect when their closed point sets share a point: touching counts as collision.
///     Answers are exact up to 1e-9 m near touching, except where a model documents otherwise.
///  2. World edits: `add_object(name, shape, world_T_object)` returns a fresh id (never reused;
///     name empty or unique; throws htamp::Error on an invalid shape or duplicate name).
///     `set_object_pose`, `set_object_enabled`, `remove_object` take a live id and throw
///     htamp::Error otherwise. New objects are enabled. `contains(id)` is false after removal;
///     `find_object(name)` gives the id of a live object with that name.
///  3. Disabled, removed and ignored objects are never hit. `ignore` is a short list of ids
///     (linear scan); ids not in the world are allowed in it and do nothing.
///  4. `set_robot_geometry(g)` replaces the robot model. Frame indices of `g.links` index the
///     `world_T_frame` span of every robot query; the span must cover the largest one (checked,
///     throws htamp::Error). Geometries on one frame never collide with each other.
///  5. `robot_hits_world(world_T_frame, ignore)`: some link shape placed at
///     world_T_frame[frame] * frame_T_shape intersects an enabled, non-ignored world object.
///  6. `robot_hits_self(world_T_frame)`: two link shapes on frames (a, b), a != b, not allowed
///     by `g.allowed`, intersect.
///  7. `attach_object(h)` sets the held object (replacing any), `detach_object()` clears it,
///     `holding()` tells. `held_hits_world(world_T_frame, ignore)` and
///     `held_hits_robot(world_T_frame)` are false when nothing is held; the latter skips links on
///     h.frame and h.allowed_frames.
///  8. `shape_hits_world(shape, world_T_shape, ignore)`: the walking-volume query, same rules as 5.
///  9. `B::supports_distance` is a constexpr bool. When true, `shape_distance_to_world(shape,
///     world_T_shape, ignore)` gives the Euclidean distance to the nearest enabled, non-ignored
///     object, 0 when it intersects one, +infinity when there is none (see
///     distance_collision_backend).
/// 10. Const queries do not allocate and touch no mutable state: they may run concurrently on
///     one object, and a copy of a backend is an independent backend (models may document a
///     narrower guarantee for particular shape pairs).
///
/// Not required: contact points, penetration depth, continuous collision, meshes, a particular
/// broadphase.
/// Models: backends::PrimitiveBackend, backends::FclBackend.
/// \see distance_collision_backend, robot_in_collision.
template <class B>
concept collision_backend =
    std::copyable<B> && std::same_as<typename B::htamp_concept, collision_backend_tag> &&
    requires(B& b, const B& cb, std::string_view name, const Shape& shape, const Isometry3& T,
             ObjectId id, bool flag, const RobotGeometry& g, const HeldObject& h,
             std::span<const Isometry3> world_T_frame, std::span<const ObjectId> ignore) {
      { b.add_object(name, shape, T) } -> std::same_as<ObjectId>;
      b.set_object_pose(id, T);
      b.set_object_enabled(id, flag);
      b.remove_object(id);
      { cb.contains(id) } -> std::same_as<bool>;
      { cb.find_object(name) } -> std::same_as<std::optional<ObjectId>>;
      b.set_robot_geometry(g);
      b.attach_object(h);
      b.detach_object();
      { cb.holding() } -> std::same_as<bool>;
      { cb.robot_hits_world(world_T_frame, ignore) } -> std::same_as<bool>;
      { cb.robot_hits_self(world_T_frame) } -> std::same_as<bool>;
      { cb.held_hits_world(world_T_frame, ignore) } -> std::same_as<bool>;
      { cb.held_hits_robot(world_T_frame) } -> std::same_as<bool>;
      { cb.shape_hits_world(shape, T, ignore) } -> std::same_as<bool>;
      requires std::same_as<std::remove_cv_t<decltype(B::supports_distance)>, bool>;
    };

/// \brief A collision_backend with the distance query of requirement 9.
template <class B>
concept distance_collision_backend =
    collision_backend<B> && B::supports_distance &&
    requires(const B& cb, const Shape& shape, const Isometry3& T,
             std::span<const ObjectId> ignore) {
      { cb.shape_distance_to_world(shape, T, ignore) } -> std::same_as<double>;
    };

/// The full state check of a robot configuration: robot vs world, robot vs itself, and the held
/// object vs world and robot. Cheapest first is not knowable here; world first, since it is the
/// usual failure.
/// A backend may offer the same check as one member (e.g. placing each link once); it is used then.
template <collision_backend B>
bool robot_in_collision(const B& backend, std::span<const Isometry3> world_T_frame,
                        std::span<const ObjectId> ignore = {}) {
  if constexpr (requires { { backend.robot_in_collision(world_T_frame, ignore) } -> std::same_as<bool>; })
    return backend.robot_in_collision(world_T_frame, ignore);
  else
    return backend.robot_hits_world(world_T_frame, ignore) ||
         backend.robot_hits_self(world_T_frame) ||
         backend.held_hits_world(world_T_frame, ignore) || backend.held_hits_robot(world_T_frame);
}

}  // namespace htamp::collision
