#pragma once
// The plan of the file format htamp-plan/1 (docs/formats.md): the value type. A deterministic
// writer and a validating loader: io/plan_file.hpp.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <variant>
#include <vector>


#include "htamp/core/pose.hpp"
#include "htamp/io/error.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

inline constexpr std::string_view plan_format = "htamp-plan/1";

/// [x, y, z, qw, qx, qy, qz]: a spatial pose as plan files write it.
using PoseArray = std::array<double, 7>;
/// [x, y, z, yaw]: an object resting upright.
using ObjectPoseArray = std::array<double, 4>;

/// One whole-body configuration of a standing trajectory.
struct BodyConfiguration {
  PoseArray base{0, 0, 0, 1, 0, 0, 0};  ///< world pose of the model's root link
  std::vector<double> joints;           ///< in Plan::joint_names order
  friend bool operator==(const BodyConfiguration&, const BodyConfiguration&) = default;
};
using Trajectory = std::vector<BodyConfiguration>;

struct MoveAction {
  Pose2 from, to;
  std::vector<Pose2> route;  ///< polyline from `from` to `to`
  friend bool operator==(const MoveAction&, const MoveAction&) = default;
};
struct MoveHoldingAction {
  std::string object;
  Pose2 from, to;
  std::vector<Pose2> route;
  friend bool operator==(const MoveHoldingAction&, const MoveHoldingAction&) = default;
};
struct PickAction {
  std::string object;
  Side hand = Side::left;
  Pose2 stance;
  PoseArray hand_pose{0, 0, 0, 1, 0, 0, 0};  ///< world pose of the hand frame at the grasp
  PoseArray grasp{0, 0, 0, 1, 0, 0, 0};      ///< object pose in the hand frame
  Trajectory approach, depart;
  friend bool operator==(const PickAction&, const PickAction&) = default;
};
struct PlaceAction {
  std::string object, table;
  Pose2 stance;
  ObjectPoseArray object_pose{0, 0, 0, 0};
  Trajectory approach, depart;
  friend bool operator==(const PlaceAction&, const PlaceAction&) = default;
};
struct PressDownAction {
  std::string button;
  Pose2 stance;
  Trajectory trajectory;  ///< from the stance configuration to the press and back
  friend bool operator==(const PressDownAction&, const PressDownAction&) = default;
};
struct PressReleaseAction {
  std::string button;
  Pose2 stance;
  Trajectory trajectory;
  friend bool operator==(const PressReleaseAction&, const PressReleaseAction&) = default;
};

using Action = std::variant<MoveAction, MoveHoldingAction, PickAction, PlaceAction,
                            PressDownAction, PressReleaseAction>;

/// The file's "type" string of an action.
inline std::string_view action_type(const Action& a) noexcept {
  static constexpr std::string_view names[] = {"move",  "move_holding", "pick",
                                               "place", "press_down",   "press_release"};
  return names[a.index()];
}
inline bool is_move(const Action& a) noexcept {
  return std::holds_alternative<MoveAction>(a) || std::holds_alternative<MoveHoldingAction>(a);
}
/// The route of a move or move_holding; nullptr for standing actions.
inline const std::vector<Pose2>* route_of(const Action& a) noexcept {
  if (auto m = std::get_if<MoveAction>(&a)) return &m->route;
  if (auto m = std::get_if<MoveHoldingAction>(&a)) return &m->route;
  return nullptr;
}
inline std::vector<Pose2>* route_of(Action& a) noexcept {
  return const_cast<std::vector<Pose2>*>(route_of(std::as_const(a)));
}
/// The stance of a standing action; nullopt for moves.
inline std::optional<Pose2> stance_of(const Action& a) noexcept {
  return std::visit(
      [](const auto& x) -> std::optional<Pose2> {
        if constexpr (requires { x.stance; }) return x.stance;
        return std::nullopt;
      },
      a);
}

struct PlanStats {
  double planning_time_s = 0, footstep_time_s = 0;
  std::uint64_t plan_length = 0, expansions = 0;
  std::map<std::string, std::uint64_t> samples;  ///< per action kind
  /// The execution-time estimate (humanoid/execution_time.hpp): total, walking and standing
  /// seconds. Optional fields of the format (docs/formats.md).
  std::optional<double> execution_time_s, walking_time_s, standing_time_s;
  friend bool operator==(const PlanStats&, const PlanStats&) = default;
};

/// The planar extent of the walking volume: a circle about the base frame or a box [sx, sy].
struct WalkingGeometry {
  std::optional<double> radius;
  std::optional<std::array<double, 2>> box;
  friend bool operator==(const WalkingGeometry&, const WalkingGeometry&) = default;
};

struct Footstep {
  std::size_t action = 0;  ///< index of the move it belongs to
  Side foot = Side::left;
  Pose2 pose;  ///< sole frame on the floor
  friend bool operator==(const Footstep&, const Footstep&) = default;
};

struct ObjectState {
  std::string on;  ///< table
  ObjectPoseArray pose{0, 0, 0, 0};
  friend bool operator==(const ObjectState&, const ObjectState&) = default;
};

struct FinalState {
  Pose2 robot;
  std::map<std::string, ObjectState> objects;
  std::map<std::string, bool> force_fields;
  std::map<std::string, ButtonState> buttons;
  friend bool operator==(const FinalState&, const FinalState&) = default;
};

struct Plan {
  static constexpr std::string_view format = plan_format;
  std::string scenario;  ///< the scenario's name
  /// The robot the plan is for, as the scenario's robot.model names it (a plain string; the
  /// program that reads the plan maps it to a robot). Empty: the file has no `robot` field.
  std::string robot;
  bool solved = false;
  std::string strategy = "star";  ///< "deferred", "rrt" or "star"
  std::uint64_t seed = 0;
  PlanStats stats;
  WalkingGeometry walking_geometry;
  std::vector<std::string> joint_names;
  std::vector<Action> actions;
  std::vector<Footstep> footsteps;
  FinalState final_state;  ///< written only when solved
  std::string reason;      ///< why not solved ("timeout", "infeasible", ...); only when unsolved

  std::vector<std::string> warnings;  ///< unknown keys found when loading; never written
  friend bool operator==(const Plan&, const Plan&) = default;
};

}  // namespace htamp::io
