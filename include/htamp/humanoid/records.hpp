#pragma once
// The geometric values the humanoid domain hands to HBF: stances, grasps, object poses, and the
// records of sampled manipulations (with their standing trajectories) and walking routes.
// HBF sees each as an opaque Value (a kind and an index); the tables here hold what they mean.
// Records never change once made: an action's con/eff is a pure function of its arguments.

#include <compare>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"

namespace htamp::humanoid {

/// One HBF value of the humanoid domain.
struct Value {
  enum class Kind : std::uint8_t { Stance, Object, Grasp, Pose, Flag, Table, Button, Manipulation, Route };
  Kind kind = Kind::Flag;
  std::uint32_t id = 0;

  friend bool operator==(const Value&, const Value&) = default;
  friend auto operator<=>(const Value&, const Value&) = default;
  static Value stance(std::size_t i) { return {Kind::Stance, static_cast<std::uint32_t>(i)}; }
  static Value object(std::size_t i) { return {Kind::Object, static_cast<std::uint32_t>(i)}; }
  static Value grasp(std::size_t i) { return {Kind::Grasp, static_cast<std::uint32_t>(i)}; }
  static Value pose(std::size_t i) { return {Kind::Pose, static_cast<std::uint32_t>(i)}; }
  static Value flag(bool b) { return {Kind::Flag, b ? 1u : 0u}; }
  static Value table(std::size_t i) { return {Kind::Table, static_cast<std::uint32_t>(i)}; }
  static Value button(std::size_t i) { return {Kind::Button, static_cast<std::uint32_t>(i)}; }
  static Value manipulation(std::size_t i) { return {Kind::Manipulation, static_cast<std::uint32_t>(i)}; }
  static Value route(std::size_t i) { return {Kind::Route, static_cast<std::uint32_t>(i)}; }
};

/// Where the robot stands, walk-ready: the planar pose of its walking base (the midpoint of the
/// soles on the floor, heading along the feet).
struct Stance {
  Pose2 base;
};

/// A way to hold an object: the object's pose in the palm frame (the plan format's `grasp`).
/// A grasp drawn from one of the hand's grasp regions stays `open` until a manipulation's IK has
/// made it: until then the hand may end anywhere in the region (`region`, in the object's frame),
/// and palm_T_object becomes where it did end.
struct Grasp {
  std::size_t object = 0;
  Isometry3 palm_T_object = Isometry3::Identity();
  std::string kind;  ///< "side" or "top"
  std::size_t region = 0;  ///< which of the object's grasp regions it was drawn from
  bool open = false;
};

/// An object at rest on a table.
struct ObjectPose {
  std::size_t object = 0;
  std::size_t table = 0;
  Isometry3 world_T_object = Isometry3::Identity();  ///< the box centre
  double yaw = 0;
};

/// A sampled Pick, Place, PressDown or PressRelease: stance, target configuration and the
/// standing trajectories. The trajectory is one list, walk-ready -> target; the action walks it
/// forward (approach) and back (depart).
struct Manipulation {
  enum class Type : std::uint8_t { Pick, Place, PressDown, PressRelease };
  Type type = Type::Pick;
  std::size_t stance = 0;
  std::size_t subject = 0;  ///< object (pick/place) or button (press)
  std::size_t grasp = 0;    ///< pick/place only
  std::size_t pose = 0;     ///< pick/place only: the object's pose on its table
  Isometry3 world_T_palm = Isometry3::Identity();
  /// Walk-ready ... target, whole-body configurations. Their frame placements are not kept: forward
  /// kinematics (0.7 us) is cheaper than copying a configuration's 52 frames, and keeping them was
  /// a quarter of a planning run (perf: allocation, page faults, copies).
  std::vector<VectorX> trajectory;
  bool holding_in = false, holding_out = false;  ///< whether the object is in the hand on the way in / out
  bool twinned = false;  ///< a place whose reversed motion was recorded as a pick (geometry.hpp)
  std::vector<std::size_t> fields_hit;  ///< force fields this motion passes through (must be disabled)
  Vector3 reach_center = Vector3::Zero();  ///< centre and radius of a sphere holding every link
  double reach_radius = 0;
  double seconds = 0;  ///< wall time of the sampler call that made it (its IK and standing trajectory)
  /// Lazy standing (GeometryParams::lazy_standing): the straight path was blocked and the
  /// constrained RRT-connect waits for the search to apply the action
  /// (HumanoidGeometry::refine_manipulation). Meanwhile `trajectory` is the unchecked straight
  /// interpolation walk-ready -> `q_target`, standing in for the motion in the lazy tests.
  bool pending = false;
  bool infeasible = false;  ///< refined, and its standing trajectory failed
  VectorX q_target;         ///< pending: the target configuration
};

/// A walking route between two stances (optionally holding an object with a grasp).
struct Route {
  std::size_t from = 0, to = 0;
  bool holding = false;
  std::size_t grasp = 0;
  bool deferred = false;  ///< planned after the search (the `deferred` strategy)
  std::vector<Pose2> waypoints;
  std::vector<std::size_t> fields_crossed;  ///< must be disabled to walk it
  double seconds = 0;  ///< wall time of the call that planned it
};

/// Every table of values. Deques: references stay valid while samplers append.
struct Records {
  std::deque<Stance> stances;
  std::deque<Grasp> grasps;
  std::deque<ObjectPose> poses;
  std::deque<Manipulation> manipulations;
  std::deque<Route> routes;
};

}  // namespace htamp::humanoid
