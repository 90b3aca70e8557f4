#pragma once
// The world states along a plan, derived from the scenario's start and the plan's actions:
// objects change at pick / place, buttons and (through the wiring) force fields at presses.
// The one replay of a plan's world state: the pictures (svg.hpp, replay_html.hpp) draw it, the
// planner writes its final_state from it (final_state_of), and the validator advances its discrete
// state with apply_action (humanoid/validate.hpp).

#include <optional>
#include <string>
#include <vector>

#include "htamp/core/pose.hpp"
#include "htamp/io/error.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

struct ObjectPlacement {
  std::string on;                 ///< the table; empty while held
  Pose2 pose;                     ///< planar pose of the centre (while held: as carried)
  double z = 0;                   ///< height of the centre
  friend bool operator==(const ObjectPlacement&, const ObjectPlacement&) = default;
};

struct WorldState {
  Pose2 robot;
  std::map<std::string, ObjectPlacement> objects;
  std::optional<std::string> held;  ///< the object in the hand, if any
  Pose2 base_T_held;                ///< the held object's planar pose in the robot's base frame
  std::map<std::string, bool> force_fields;
  std::map<std::string, ButtonState> buttons;
};

/// The state at the start of the scenario.
HTAMP_DECL WorldState initial_state(const Scenario& s);

/// Applies action number `index` of a plan to `w`. Names the plan cannot mean in this scenario
/// (an unknown object, placing what is not held) throw InputError on `plan_name`, `actions[i]...`.
HTAMP_DECL void apply_action(const Scenario& s, WorldState& w, const Action& a, std::size_t index,
                             const std::string& plan_name = "<plan>");

/// states[0] is the start; states[i + 1] the state after actions[i].
HTAMP_DECL std::vector<WorldState> states_along(const Scenario& s, const Plan& p,
                                                const std::string& plan_name = "<plan>");

/// The plan file's final_state of a state: objects as [x, y, z, yaw] on their tables.
HTAMP_DECL FinalState final_state_of(const WorldState& w);

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/replay.ipp"
#endif
