#pragma once
// What htamp-validate finds and with which tolerances (humanoid/validate.hpp is the checker): the
// rules, the options and the report, apart from the checker so that a unit that only reads a
// report does not compile the checker.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/core/types.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::humanoid {

/// What a violation breaks. One entry per rule of docs/validate.md.
enum class Check : std::uint8_t {
  plan_format,        ///< format string, solved plan without walking geometry, ...
  scenario_name,      ///< the plan is for another scenario
  robot_model,        ///< the plan names another robot than the one it is checked against
  joint_names,        ///< a joint_names entry the model does not have
  action_sequence,    ///< an action the state does not allow (pick while holding, unknown name, ...)
  stance,             ///< a standing action's stance is not where the robot stands
  route_endpoints,    ///< from / to / route ends do not meet the stances
  route_room,         ///< walking geometry leaves the room
  route_collision,    ///< walking geometry or carried object hits the world
  footstep_sequence,  ///< missing footsteps, feet not alternating
  footstep_step,      ///< walking::check_step refuses a step
  footstep_room,      ///< a sole rectangle leaves the room
  footstep_collision, ///< a sole rectangle overlaps an obstacle, table or enabled field
  footstep_squared_up,///< the feet do not end squared up at the route's end
  trajectory_empty,   ///< a standing action without the configurations it needs
  joint_limits,
  sole_pose,          ///< soles not flat on the floor at the stance
  balance,            ///< CoM outside the support polygon
  world_collision,    ///< robot links against the world as it is at that step
  self_collision,
  held_collision,     ///< held object (or the object at the hand) against world or robot
  configuration_gap,  ///< consecutive configurations too far apart (motion not covered)
  hand_pose,          ///< pick: palm not at hand_pose
  grasp_object,       ///< pick: hand_pose * grasp is not where the object is
  place_pose,         ///< place: palm * grasp is not object_pose, or not resting on the top
  place_support,      ///< place: footprint not fully on the table top
  place_overlap,      ///< place: overlaps another object or an obstacle
  press,              ///< press: palm never reaches the press point
  final_state,        ///< final_state differs from the state the actions lead to
  goal,               ///< the scenario's goal is not met
};

inline const char* to_string(Check c) noexcept {
  static constexpr const char* names[] = {
      "plan_format",     "scenario_name",       "robot_model",     "joint_names",
      "action_sequence", "stance",              "route_endpoints", "route_room",
      "route_collision", "footstep_sequence",   "footstep_step",   "footstep_room",
      "footstep_collision", "footstep_squared_up", "trajectory_empty", "joint_limits",
      "sole_pose",       "balance",             "world_collision", "self_collision",
      "held_collision",  "configuration_gap",   "hand_pose",       "grasp_object",
      "place_pose",      "place_support",       "place_overlap",   "press",
      "final_state",     "goal"};
  return names[static_cast<std::size_t>(c)];
}

/// Tolerances and resolutions; docs/validate.md explains each default.
struct ValidateOptions {
  /// The robot's configuration at the start (walk-ready, at the scenario's start pose; only its
  /// joints matter). Default: the robot's walk-ready posture (walk_ready_q).
  std::optional<VectorX> start_posture;
  // Soles of every standing configuration.
  double sole_height = 1e-4;     ///< [m] |z| of each sole frame
  double sole_tilt = 1e-3;       ///< [rad] angle between a sole's normal and world +z
  double stance_position = 1e-3; ///< [m] each sole vs stance * (0, +-stance_width / 2)
  double stance_angle = 1e-3;    ///< [rad] each sole's yaw vs the stance heading
  double com_margin = 0.0;       ///< [m] CoM this far inside the support polygon
  double joint_limit_slack = 1e-9;
  // Motion between consecutive configurations of a trajectory (and across actions).
  double max_joint_step = 0.1;   ///< [rad] largest change of any joint
  double max_base_step = 0.02;   ///< [m] pelvis translation (relative to the stance)
  double max_base_turn = 0.02;   ///< [rad] pelvis rotation (relative to the stance)
  // Manipulation.
  double hand_position = 1e-4, hand_angle = 1e-3;      ///< pick: palm vs hand_pose
  double object_position = 1e-3, object_angle = 2e-3;  ///< object poses derived through grasp
  double press_distance = 0.01;  ///< [m] palm to press point at the deepest configuration
  /// [m] the held or hand-contact object's box is shrunk by this on every side for collision
  /// tests, so that a block resting on a table top (touching it) is not a collision.
  double contact_shrink = 1e-3;
  /// [m] the hand (palm, fingers, wrist) may touch the object it grasps or releases only while the
  /// palm is this close to its grasp pose; farther away, a touch is a collision like any other.
  double contact_reach = 0.1;
  // Walking.
  double route_step = 0.02;      ///< [m] dense route sampling
  double route_turn = 0.02;      ///< [rad]
  /// [m] height of the walking geometry from the floor. Default: the robot's walking_height().
  std::optional<double> walking_height;
  double endpoint = 1e-6;        ///< [m, rad] route ends vs stances (the planner copies them)
  double squared_up = 1e-3;      ///< [m, rad] last feet vs the route end's stance feet
  /// The step limits footsteps are checked against. Default: the robot's footstep_params().
  std::optional<walking::FootstepParams> footsteps;
  // Final state and goal.
  double final_state_tolerance = 1e-6;  ///< [m, rad]
  double start_position = 0.05, start_angle = 0.1;  ///< goal robot_at_start
};

/// One broken rule: which action (none: the plan as a whole), where in it, what, by how much.
struct Violation {
  Check check = Check::plan_format;
  std::optional<std::size_t> action;
  std::string where;   ///< e.g. "approach[3..7]", "route segment 2", "footsteps[4]"
  std::string detail;  ///< what is wrong, with the measured figure
  double amount = 0;   ///< by how much (m or rad; 0 when not a measure, e.g. a name)

  std::string describe() const {
    std::ostringstream s;
    if (action) s << "action " << *action << ": ";
    else s << "plan: ";
    s << to_string(check);
    if (!where.empty()) s << " at " << where;
    s << ": " << detail;
    return s.str();
  }
};

struct ValidationReport {
  bool solved = true;
  std::string reason;  ///< of an unsolved plan
  std::vector<Violation> violations;
  std::size_t configurations = 0, route_poses = 0, footsteps = 0;  ///< how much was checked

  /// Valid: solved and nothing broken.
  bool valid() const noexcept { return solved && violations.empty(); }
  std::size_t count(Check c) const noexcept {
    return static_cast<std::size_t>(std::count_if(violations.begin(), violations.end(),
                                                  [c](const Violation& v) { return v.check == c; }));
  }
  bool has(Check c) const noexcept { return count(c) > 0; }
  std::string summary() const {
    std::ostringstream s;
    if (!solved) {
      s << "plan not solved: " << reason;
      return s.str();
    }
    s << (violations.empty() ? "valid" : "invalid") << ": " << violations.size() << " violation"
      << (violations.size() == 1 ? "" : "s") << "; checked " << configurations << " configurations, "
      << route_poses << " route poses, " << footsteps << " footsteps";
    return s.str();
  }
};

}  // namespace htamp::humanoid
